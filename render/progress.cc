#include "render/progress.h"

#include <unistd.h>

#include <cstdio>

namespace gimbal::render {

Progress::Progress(std::string what, int total, bool quiet, std::string unit)
    : what_(std::move(what)), unit_(std::move(unit)), total_(total), quiet_(quiet), tty_(isatty(2) != 0),
      start_(std::chrono::steady_clock::now()) {}

std::string Progress::line(const std::string& what, int done, int total, const std::string& unit, double elapsed) {
  char buf[256];
  if (done >= total || done <= 0) {
    std::snprintf(buf, sizeof buf, "%s: %d/%d %s, %.1f s", what.c_str(), done, total, unit.c_str(), elapsed);
  } else {   // the rate so far, applied to what is left
    const double left = elapsed * double(total - done) / double(done);
    std::snprintf(buf, sizeof buf, "%s: %d/%d %s, %.1f s, %.1f s left", what.c_str(), done, total, unit.c_str(), elapsed,
                  left);
  }
  return buf;
}

void Progress::update(int done) {
  if (quiet_ || total_ <= 0) return;
  const int percent = int(100.0 * done / total_);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) {
    if (percent == last_percent_ && done != total_) return;
    std::fprintf(stderr, "\r%s   ", line(what_, done, total_, unit_, elapsed).c_str());
    std::fflush(stderr);
  } else if (percent / 25 != last_percent_ / 25 || done == total_) {
    std::fprintf(stderr, "%s\n", line(what_, done, total_, unit_, elapsed).c_str());
  }
  last_percent_ = percent;
}

void Progress::finish() {
  if (!quiet_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace gimbal::render
