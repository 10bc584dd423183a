#pragma once
// The line a long headless run keeps up to date on a terminal: frames done, frames a second and
// the time left, rewritten in place ("\r"). Nothing at all when the stream is not a terminal (a
// log, a pipe, a test), nor for runs that end within kDelay: a quick run prints only its result.
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

namespace cg::output {

// "frame 120/500 (24 %), 23.4 frames/s, 16 s left"; `elapsed` is the time the first `done`
// frames took. Before a rate is known: "frame 0/500".
std::string progress_text(int done, int total, double elapsed_seconds);

class ProgressLine {
 public:
  using Clock = std::function<double()>;  // seconds, steady
  static constexpr double kDelay = 1.0;     // first line after this long
  static constexpr double kInterval = 0.2;  // then at most this often

  // Shown on `stream` when `terminal` (by default: when the stream is one).
  ProgressLine(std::FILE* stream, int total);
  ProgressLine(std::FILE* stream, int total, bool terminal, Clock clock);
  ~ProgressLine() { clear(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // `done` frames are finished.
  void update(int done);
  // Wipes the line (before the run's result, or an error, is printed).
  void clear();
  bool shown() const { return shown_; }

 private:
  std::FILE* stream_;
  int total_;
  bool terminal_;
  Clock clock_;
  double start_;
  double last_ = -1.0;
  bool shown_ = false;
};

}  // namespace cg::output
