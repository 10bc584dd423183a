#pragma once
// A FrameSink that hands frames to another sink on a worker thread, so that the render thread
// draws frame k + 1 while frame k is encoded and written. At most `depth` frames wait; write()
// blocks while that many do. Frames the inner sink is done with come back through spare(), so a
// run cycles through depth + 2 frame buffers instead of touching new memory every frame.
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "output/frame_sink.hpp"

namespace cg::output {

class BackgroundSink final : public FrameSink {
 public:
  explicit BackgroundSink(std::unique_ptr<FrameSink> inner, std::size_t depth = 2);
  ~BackgroundSink() override;
  BackgroundSink(const BackgroundSink&) = delete;
  BackgroundSink& operator=(const BackgroundSink&) = delete;

  void write(int index, Image&& frame) override;
  void finish() override;
  Image spare() override;

 private:
  struct Job {
    int index;
    Image frame;
  };
  void work();
  void rethrow_failure();  // with the lock held

  std::unique_ptr<FrameSink> inner_;
  std::size_t depth_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  std::vector<Image> spares_;
  bool busy_ = false;      // the worker is inside inner_->write
  bool closing_ = false;   // no more frames come
  std::exception_ptr failure_;
  std::thread worker_;     // last: starts once everything above exists
};

}  // namespace cg::output
