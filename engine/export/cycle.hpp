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

}  // namespace cg::gltf_export
