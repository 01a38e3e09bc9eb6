#pragma once
// Writes PNGs on a background thread so that encoding overlaps rendering (2 cores: both busy).
// Images come from a small pool, so the frame loop allocates nothing once it runs.
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "render/image.h"

namespace gimbal::render {

class PngWriter {
 public:
  explicit PngWriter(int pool_size = 3);
  ~PngWriter();   // waits for the queue (errors after finish() are dropped)

  // An image to render into (blocks while all are queued). Rethrows a failed write.
  Image* acquire();
  // Queues `image` (from acquire) to be written to `file`; the writer returns it to the pool.
  void submit(Image* image, std::filesystem::path file);
  // Waits until everything queued is written; rethrows the first error.
  void finish();

 private:
  void run();
  std::vector<Image> pool_;
  std::vector<Image*> free_;
  std::deque<std::pair<Image*, std::filesystem::path>> queue_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::exception_ptr error_;
  bool stop_ = false;
  int busy_ = 0;
  std::thread thread_;
};

}  // namespace gimbal::render
