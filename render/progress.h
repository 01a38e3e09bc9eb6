#pragma once
// A one-line progress meter on stderr with an estimate of the time left:
//   render iso: 120/300 frames, 4.1 s, 6.2 s left
// On a terminal the line is rewritten in place; otherwise a line at every quarter.
#include <chrono>
#include <string>

namespace gimbal::render {

class Progress {
 public:
  Progress(std::string what, int total, bool quiet, std::string unit = "frames");
  void update(int done);
  void finish();
  // The line for `done` of `total` after `elapsed` seconds (for tests).
  static std::string line(const std::string& what, int done, int total, const std::string& unit, double elapsed);

 private:
  std::string what_, unit_;
  int total_, last_percent_ = -1;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace gimbal::render
