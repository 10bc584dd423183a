#include "output/progress_line.hpp"

#include <unistd.h>

#include <cmath>

namespace cg::output {

namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string duration_text(double s) {
  char buf[48];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.0f s", std::ceil(s));
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%d h %02d min", static_cast<int>(s) / 3600, static_cast<int>(s) % 3600 / 60);
  return buf;
}

}  // namespace

std::string progress_text(int done, int total, double elapsed) {
  char buf[160];
  const int percent = total > 0 ? static_cast<int>(100.0 * done / total) : 0;
  if (done <= 0 || !(elapsed > 0)) {
    std::snprintf(buf, sizeof buf, "frame %d/%d", done, total);
    return buf;
  }
  const double rate = done / elapsed;
  std::snprintf(buf, sizeof buf, "frame %d/%d (%d %%), %.1f frames/s, %s left", done, total, percent, rate,
                duration_text((total - done) / rate).c_str());
  return buf;
}

ProgressLine::ProgressLine(std::FILE* stream, int total)
    : ProgressLine(stream, total, ::isatty(::fileno(stream)) == 1, steady_seconds) {}

ProgressLine::ProgressLine(std::FILE* stream, int total, bool terminal, Clock clock)
    : stream_(stream), total_(total), terminal_(terminal), clock_(std::move(clock)), start_(clock_()) {}

void ProgressLine::update(int done) {
  if (!terminal_ || total_ <= 1) return;
  const double now = clock_();
  if (now - start_ < kDelay || (last_ >= 0 && now - last_ < kInterval && done < total_)) return;
  last_ = now;
  // \r back to the line's start, \033[K: erase what a longer previous line left.
  std::fprintf(stream_, "\r%s\033[K", progress_text(done, total_, now - start_).c_str());
  std::fflush(stream_);
  shown_ = true;
}

void ProgressLine::clear() {
  if (!shown_) return;
  std::fputs("\r\033[K", stream_);
  std::fflush(stream_);
  shown_ = false;
}

}  // namespace cg::output
