#pragma once
// The window's recent frame times, for the panel's frame-rate figure and its graph. Wall-clock
// seconds between drawn frames go in; no clock is read here.
#include <array>
#include <cstddef>

namespace cg::view {

class FrameTimes {
 public:
  static constexpr std::size_t kCapacity = 120;  // frames kept for the graph

  void add(double seconds);
  // Frames a second over the kept frames (0 before the first).
  double fps() const;
  // Milliseconds of the kept frames, oldest first, into `out`; returns how many.
  std::size_t milliseconds(std::array<float, kCapacity>& out) const;
  double max_milliseconds() const;
  std::size_t count() const { return count_; }

 private:
  std::array<double, kCapacity> seconds_{};
  std::size_t next_ = 0;   // where the next frame goes
  std::size_t count_ = 0;  // kept frames, at most kCapacity
};

}  // namespace cg::view
