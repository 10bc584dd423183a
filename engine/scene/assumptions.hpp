#pragma once
// The kinds of assumption the loader makes to read what a course engine would have read (C's
// atof-style numbers, defaults for what is missing, no range checks). Each kind is reported once
// per scene file, at its first place, with a count of the rest; under LoadOptions::strict each
// is refused with the message the loader gave before it read such files (docs/scene-format.md,
// "What is read leniently, and how").
#include <cstddef>

namespace cg::scene {

enum class Assumption {
  kNumberPrefix,        // "150'", "-42,2": the number at the start of the text
  kNoNumber,            // "#distance": no number at the start, read as 0
  kEmptyValue,          // "": read as 0
  kMissingValue,        // a coordinate, angle or colour channel left out: its default
  kNegativeTime,        // time="-40": the motion run the other way
  kColourClamped,       // a colour channel past its range: clamped
  kColourRescaled,      // a 0..1 colour written on the 0..255 scale: divided by 255
  kShininessClamped,    // past GL's 0..128: clamped
  kSpotWithoutCutoff,   // GL's default cutoff, 180 degrees
  kZeroAxis,            // a rotate about the zero vector: no rotation
  kZeroDirection,       // a light's zero direction: GL's default
  kCameraUp,            // a zero up, or one along the view: a fallback up
  kLightTypeSpelling,   // DIR, pointlight, ...: the type they spell
  kColourOnColor,       // <color R G B/>: its diffuse colour
  kShortPath,           // a timed translate with fewer than 4 points: no motion
  kModelWithoutFile,    // <model> with no file: skipped
  kClosingTag,          // a closing tag mended where exactly one mend reads the file
  kCount
};

inline constexpr std::size_t kAssumptionKinds = static_cast<std::size_t>(Assumption::kCount);

}  // namespace cg::scene
