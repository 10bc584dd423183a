#pragma once
// The length of the one animation an export writes: the scene's common cycle, when there is a
// reasonable one (docs/formats.md, "Animation").
#include <string>
#include <vector>

namespace cg::gltf_export {

struct Cycle {
  double seconds = 0.0;  // 0: nothing is animated
  bool common = true;    // every period divides `seconds`: the animation loops seamlessly
  std::string note;      // when !common: which periods do not fit, and why
};

// Periods are taken as the decimals they were written as (a period within 1e-9 of a fraction
// with denominator at most 10 000 is that fraction). The cycle is their least common multiple
// when it is at most `max_seconds`; otherwise it is the longest period, and the motions whose
// periods do not divide it jump back once a cycle. Periods must be > 0.
Cycle common_cycle(const std::vector<double>& periods, double max_seconds);

// How many laps of `period` one loop of the loops layout spans. A player loops at the loop's
// length as the file stores it, a float: off from N * period by that rounding, the loop drifts
// from the engine a little every repeat. Blender counts time in frames, floats too, at 24 a
// second by default: its loop is the float nearest 24 times the file's. The fewest laps N in
// [1, max_laps] whose drift, on both clocks, over `horizon` seconds of play stays within
// `drift_laps` laps; where none does, the N that drifts least. (0.0175 s, Phobos's spin, as a
// float is 4e-9 of itself long: 0.9 degrees off after 10 000 s; 25 laps are 0.4375 s, which a
// float holds exactly, as it does 24 times that.)
struct LoopLength {
  int laps = 1;
  double drift_laps = 0.0;  // over the horizon
};
LoopLength loop_laps(double period, double horizon, double drift_laps, int max_laps);

}  // namespace cg::gltf_export
