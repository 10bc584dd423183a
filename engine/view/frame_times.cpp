#include "view/frame_times.hpp"

#include <algorithm>

namespace cg::view {

void FrameTimes::add(double seconds) {
  seconds_[next_] = std::max(seconds, 0.0);
  next_ = (next_ + 1) % kCapacity;
  count_ = std::min(count_ + 1, kCapacity);
}

double FrameTimes::fps() const {
  double total = 0.0;
  for (std::size_t i = 0; i < count_; ++i) total += seconds_[i];
  return total > 0.0 ? static_cast<double>(count_) / total : 0.0;
}

std::size_t FrameTimes::milliseconds(std::array<float, kCapacity>& out) const {
  const std::size_t oldest = count_ < kCapacity ? 0 : next_;
  for (std::size_t i = 0; i < count_; ++i)
    out[i] = static_cast<float>(seconds_[(oldest + i) % kCapacity] * 1000.0);
  return count_;
}

double FrameTimes::max_milliseconds() const {
  double m = 0.0;
  for (std::size_t i = 0; i < count_; ++i) m = std::max(m, seconds_[i]);
  return m * 1000.0;
}

}  // namespace cg::view
