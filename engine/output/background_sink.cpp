#include "output/background_sink.hpp"

namespace cg::output {

BackgroundSink::BackgroundSink(std::unique_ptr<FrameSink> inner, std::size_t depth)
    : inner_(std::move(inner)), depth_(depth < 1 ? 1 : depth), worker_([this] { work(); }) {}

BackgroundSink::~BackgroundSink() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    queue_.clear();  // not finished: stop as soon as the frame in hand is done
  }
  changed_.notify_all();
  worker_.join();
}

void BackgroundSink::rethrow_failure() {
  if (failure_) std::rethrow_exception(failure_);
}

void BackgroundSink::write(int index, Image&& frame) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return failure_ || queue_.size() < depth_; });
  rethrow_failure();
  queue_.push_back({index, std::move(frame)});
  changed_.notify_all();
}

void BackgroundSink::finish() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return failure_ || (queue_.empty() && !busy_); });
    rethrow_failure();
  }
  inner_->finish();
}

Image BackgroundSink::spare() {
  std::lock_guard lock(mutex_);
  if (spares_.empty()) return {};
  Image image = std::move(spares_.back());
  spares_.pop_back();
  return image;
}

void BackgroundSink::work() {
  std::unique_lock lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
    if (queue_.empty()) return;  // closing, nothing left
    Job job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    std::exception_ptr failed;
    Image done;
    try {
      inner_->write(job.index, std::move(job.frame));
      done = inner_->spare();
    } catch (...) {
      failed = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (done.width > 0) spares_.push_back(std::move(done));
    if (failed) {
      failure_ = failed;
      queue_.clear();
    }
    changed_.notify_all();
    if (failure_) {
      changed_.wait(lock, [&] { return closing_; });
      return;
    }
  }
}

}  // namespace cg::output
