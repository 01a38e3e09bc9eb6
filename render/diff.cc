#include "render/diff.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "common/errors.h"
#include "render/png_reader.h"

namespace gimbal::render {
namespace fs = std::filesystem;

namespace {

struct Frame {
  std::string name;                // relative path
  std::optional<double> time;
};

// The time chunk of a PNG: write_png puts it right after the header, so the first bytes suffice.
std::optional<double> time_of(const fs::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) throw RenderError(file.string() + ": cannot open");
  uint8_t head[256];
  const size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  for (size_t pos = 8; pos + 12 <= n;) {
    const uint32_t len = uint32_t(head[pos]) << 24 | uint32_t(head[pos + 1]) << 16 | uint32_t(head[pos + 2]) << 8 | head[pos + 3];
    if (std::memcmp(&head[pos + 4], "IDAT", 4) == 0 || len > n - pos - 12) break;
    if (std::memcmp(&head[pos + 4], "tEXt", 4) == 0) {
      const std::string text(reinterpret_cast<const char*>(&head[pos + 8]), len);
      const size_t nul = text.find('\0');
      if (nul != std::string::npos && text.compare(0, nul, kPngTimeKey) == 0) return std::strtod(text.c_str() + nul + 1, nullptr);
    }
    pos += 12 + len;
  }
  return std::nullopt;
}

std::vector<Frame> frames_under(const fs::path& dir) {
  std::vector<Frame> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().extension() != ".png") continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel.size() >= 9 && rel.compare(rel.size() - 9, 9, ".diff.png") == 0) continue;
    out.push_back({rel, time_of(e.path())});
  }
  std::sort(out.begin(), out.end(), [](const Frame& x, const Frame& y) { return x.name < y.name; });
  return out;
}

bool same_time(double x, double y) { return std::abs(x - y) <= 1e-9 * (1 + std::abs(x)); }

std::string folder_of(const std::string& rel) { return fs::path(rel).parent_path().string(); }

// Pairs by (folder, time) when every frame has a time, else by relative path.
std::vector<PathDiff> pair_frames(const std::vector<Frame>& fa, const std::vector<Frame>& fb, bool& by_time) {
  by_time = !fa.empty() && !fb.empty();
  for (const auto* list : {&fa, &fb})
    for (const Frame& f : *list) by_time = by_time && f.time.has_value();
  std::vector<PathDiff> out;
  std::vector<bool> used(fb.size(), false);
  std::map<std::string, size_t> b_by_name;
  for (size_t j = 0; j < fb.size(); ++j) b_by_name[fb[j].name] = j;
  for (const Frame& f : fa) {
    PathDiff d;
    d.name = f.name;
    d.time = f.time;
    size_t match = fb.size();
    if (by_time) {
      for (size_t j = 0; j < fb.size() && match == fb.size(); ++j)
        if (!used[j] && folder_of(fb[j].name) == folder_of(f.name) && same_time(*fb[j].time, *f.time)) match = j;
    } else if (const auto it = b_by_name.find(f.name); it != b_by_name.end()) {
      match = it->second;
    }
    if (match == fb.size()) {
      d.side = PathDiff::kOnlyA;
    } else {
      used[match] = true;
      if (fb[match].name != f.name) d.name_b = fb[match].name;
    }
    out.push_back(d);
  }
  for (size_t j = 0; j < fb.size(); ++j)
    if (!used[j]) {
      PathDiff d;
      d.name = fb[j].name;
      d.time = fb[j].time;
      d.side = PathDiff::kOnlyB;
      out.push_back(d);
    }
  return out;
}

// `inner` is `outer` or lies inside it.
bool inside(const fs::path& inner, const fs::path& outer) {
  std::error_code ec;
  const fs::path i = fs::weakly_canonical(fs::absolute(inner), ec), o = fs::weakly_canonical(fs::absolute(outer), ec);
  auto oi = o.begin(), ii = i.begin();
  for (; oi != o.end(); ++oi, ++ii)
    if (ii == i.end() || *ii != *oi) return false;
  return true;
}

std::string time_text(const std::optional<double>& t) {
  if (!t) return "";
  char buf[48];
  std::snprintf(buf, sizeof buf, "t = %.6g s", *t);
  return buf;
}

void report(const PathDiff& d, const DiffOptions& opt, bool quiet) {
  if (quiet) return;
  std::string name = d.name + (d.name_b.empty() ? "" : " ~ " + d.name_b);
  if (d.side == PathDiff::kOnlyA) std::printf("%-40s only in A (%s)  FAIL\n", name.c_str(), time_text(d.time).c_str());
  else if (d.side == PathDiff::kOnlyB) std::printf("%-40s only in B (%s)  FAIL\n", name.c_str(), time_text(d.time).c_str());
  else if (d.result.pass) std::printf("%-40s %s  ok\n", name.c_str(), d.result.summary().c_str());
  else std::printf("%-40s %s  FAIL: %s\n", name.c_str(), d.result.summary().c_str(), failed_limits(d.result, opt).c_str());
}

}  // namespace

void check_diff_options(const DiffOptions& o) {
  if (o.pixel_tolerance < 0 || o.pixel_tolerance > 255)
    throw InputError("--tolerance " + std::to_string(o.pixel_tolerance) + ": a channel difference in 0..255");
  if (!(o.max_fraction >= 0 && o.max_fraction <= 1))
    throw InputError("--max-fraction " + std::to_string(o.max_fraction) + ": a fraction of the pixels in 0..1");
  if (!(o.max_rms >= 0 && o.max_rms <= 255))
    throw InputError("--max-rms " + std::to_string(o.max_rms) + ": an RMS of channel differences in 0..255");
}

std::string failed_limits(const DiffResult& r, const DiffOptions& o) {
  if (!r.same_size) return "the images have different sizes";
  std::string out;
  char buf[160];
  if (r.fraction > o.max_fraction) {
    std::snprintf(buf, sizeof buf, "%.4g%% of pixels differ by more than %d (limit %.4g%%)", 100 * r.fraction,
                  o.pixel_tolerance, 100 * o.max_fraction);
    out = buf;
  }
  if (r.rms > o.max_rms) {
    std::snprintf(buf, sizeof buf, "rms %.4g > %.4g", r.rms, o.max_rms);
    out += (out.empty() ? "" : "; ") + std::string(buf);
  }
  return out;
}

int DiffReport::failed() const {
  int n = 0;
  for (const auto& d : images) n += d.pass() ? 0 : 1;
  return n;
}

DiffReport diff_paths(const fs::path& a, const fs::path& b, const DiffOptions& opt, const fs::path& diff_dir, bool quiet,
                      int threads) {
  check_diff_options(opt);
  for (const auto& p : {a, b})
    if (!fs::exists(p)) throw RenderError(p.string() + ": no such file or folder");
  if (fs::is_regular_file(a) != fs::is_regular_file(b))
    throw InputError("diff: compare two images or two folders, not " + a.string() + " with " + b.string());
  const bool files = fs::is_regular_file(a);
  auto folder = [](const fs::path& p) { return p.parent_path().empty() ? fs::path(".") : p.parent_path(); };
  if (!diff_dir.empty()) {   // where the diff images would go, against the folders of the inputs
    const fs::path target = !files || fs::is_directory(diff_dir) ? diff_dir : folder(diff_dir);
    for (const auto& p : {a, b})
      if (inside(target, files ? folder(p) : p))
        throw InputError("-o " + diff_dir.string() + ": inside the input folder " + (files ? folder(p) : p).string() +
                         " (diff images never go into an input folder)");
  }
  DiffReport rep;
  if (files) {
    PathDiff d;
    d.name = a.filename().string();
    if (b.filename() != a.filename()) d.name_b = b.filename().string();
    rep.images.push_back(d);
  } else {
    rep.images = pair_frames(frames_under(a), frames_under(b), rep.by_time);
    if (rep.images.empty()) throw RenderError(a.string() + ": no PNG images in either folder");
    bool any = false;
    for (const auto& d : rep.images) any = any || d.side == PathDiff::kBoth;
    if (!any && rep.by_time)
      throw InputError("diff: no frame of " + a.string() + " has the time of a frame of " + b.string() +
                       " (frames of different times are not compared)");
  }
  // The comparisons, on every core: each pair read, compared and its diff image written by one thread.
  const int n = int(rep.images.size());
  const int workers = std::max(1, std::min(threads > 0 ? threads : int(std::thread::hardware_concurrency()), n));
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    try {
      for (int i = next++; i < n; i = next++) {
        PathDiff& d = rep.images[size_t(i)];
        if (d.side != PathDiff::kBoth) continue;
        const fs::path fa = files ? a : a / d.name, fb = files ? b : b / (d.name_b.empty() ? d.name : d.name_b);
        const Image ia = read_png_with_time(fa), ib = read_png_with_time(fb);
        if (ia.time && ib.time && !same_time(*ia.time, *ib.time))
          throw InputError("diff: " + fa.string() + " is the frame at " + time_text(ia.time) + ", " + fb.string() +
                           " at " + time_text(ib.time) + ": frames of different times are not compared");
        d.time = ia.time;
        Image diff;
        d.result = compare_images(ia, ib, opt, diff_dir.empty() ? nullptr : &diff);
        if (d.result.pass || !d.result.same_size || diff_dir.empty()) continue;
        fs::path file = diff_dir;
        if (!files) file = (diff_dir / d.name).replace_extension(".diff.png");
        else if (fs::is_directory(file)) file /= a.stem().string() + ".diff.png";
        std::error_code ec;
        if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), ec);
        if (ec) throw RenderError(file.parent_path().string() + ": cannot create folder (" + ec.message() + ")");
        write_png(file, diff);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next = n;
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < workers; ++k) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  for (const auto& d : rep.images) report(d, opt, quiet);
  return rep;
}

}  // namespace gimbal::render
