#include "solver/io/run_directory.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "common/run_format.h"

namespace gimbal {

namespace fs = std::filesystem;

namespace {

// True when dir/model.json is one gimbal wrote (format gimbal-model/1).
bool is_run_directory(const fs::path& dir) {
  std::ifstream in(dir / "model.json");
  if (!in) return false;
  try {
    const nlohmann::json m = nlohmann::json::parse(in);
    return m.is_object() && m.value("format", std::string()) == run_format::kModelFormat;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

// What a run and its renders write at the top of RUN/ (docs/run_directory.md).
bool is_run_output(const fs::directory_entry& e) {
  const std::string name = e.path().filename().string();
  if (e.is_directory()) return name == "frames" || name == "plots" || name == "meshes";
  const std::string ext = e.path().extension().string();
  return name == "model.json" || name == "trajectory.csv" || name == "outputs.csv" || name == "summary.json" ||
         name == "strip.png" || name == "ghost.png" || ext == ".mp4" || ext == ".gif" || ext == ".webm" ||
         (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0);
}

std::string write_all(const fs::path& file, const std::string& text) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) return std::strerror(errno);
  const size_t n = std::fwrite(text.data(), 1, text.size(), f);
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (n != text.size()) return std::strerror(write_errno);
  if (!closed) return std::strerror(errno);
  return "";
}

}  // namespace

void prepare_run_directory(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError(dir.string() + ": is a file, not a folder (-o names the run directory to write)");
  if (!fs::exists(st)) {
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir.string() + ": cannot create the run directory: " + ec.message());
  } else if (is_run_directory(dir)) {
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (is_run_output(e)) fs::remove_all(e.path(), ec);
    if (ec) throw InputError(dir.string() + ": cannot clear the earlier run: " + ec.message());
  } else if (!fs::is_empty(dir, ec)) {
    throw InputError(dir.string() + ": a folder with other contents, not a run directory (no model.json of "
                     "gimbal): give a new or empty folder, or an earlier run directory to replace");
  }
  if (access(dir.c_str(), W_OK) != 0)
    throw InputError(dir.string() + ": cannot write in the run directory: " + std::strerror(errno));
}

std::string write_file_atomically(const fs::path& file, const std::string& text) {
  fs::path tmp = file;
  tmp += ".tmp";
  const std::string why = write_all(tmp, text);
  std::error_code ec;
  if (why.empty()) {
    fs::rename(tmp, file, ec);
    if (!ec) return "";
  }
  fs::remove(tmp, ec);
  return write_all(file, text);  // in place: a full disk has the old file's space for it
}

}  // namespace gimbal
