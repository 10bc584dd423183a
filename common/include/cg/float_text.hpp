#pragma once
// Fast float -> decimal text for the model writers.
//
// Contract: the text reads back (with any correctly rounding reader: std::from_chars, strtof) to
// exactly the same float. It is the shortest such decimal in all but rare tie cases, where it may
// be one digit longer; never more than 9 significant digits. Values with |x| in about [10^-3, 2^24)
// are written in fixed notation ("-0.25", "1234.5"); others (tiny, huge, subnormal) in whatever
// form std::to_chars picks ("1e-30"). Both zeros are written "0". `out` needs room for
// kMaxFloatChars characters; returns the end of what was written. x must be finite.
namespace cg {

inline constexpr int kMaxFloatChars = 32;

char* format_float(char* out, float x);

}  // namespace cg
