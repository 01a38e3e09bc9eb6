#include "render/png_writer.h"

namespace gimbal::render {

PngWriter::PngWriter(int pool_size) : pool_(size_t(pool_size)) {
  for (auto& img : pool_) free_.push_back(&img);
  thread_ = std::thread([this] { run(); });
}

PngWriter::~PngWriter() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

Image* PngWriter::acquire() {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [this] { return !free_.empty() || error_; });
  if (error_) std::rethrow_exception(error_);
  Image* img = free_.back();
  free_.pop_back();
  return img;
}

void PngWriter::submit(Image* image, std::filesystem::path file) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    queue_.emplace_back(image, std::move(file));
  }
  cv_.notify_all();
}

void PngWriter::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [this] { return (queue_.empty() && busy_ == 0) || error_; });
  if (error_) std::rethrow_exception(error_);
}

void PngWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
    if (queue_.empty()) {
      if (stop_) return;
      continue;
    }
    auto [img, file] = std::move(queue_.front());
    queue_.pop_front();
    ++busy_;
    const bool failed_before = error_ != nullptr;
    lock.unlock();
    std::exception_ptr err;
    if (!failed_before) {
      try {
        write_png(file, *img);
      } catch (...) {
        err = std::current_exception();
      }
    }
    lock.lock();
    --busy_;
    if (err && !error_) error_ = err;
    free_.push_back(img);
    cv_.notify_all();
  }
}

}  // namespace gimbal::render
