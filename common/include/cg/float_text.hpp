#pragma once
// Fast float -> decimal text for the model writers.
//
// Contract: the text reads back (with any correctly rounding reader: std::from_chars, strtof,
// iostream >>) to exactly the same float, and has the fewest significant digits that do (at most
// 9), the nearest such decimal when several tie in length. Values with |x| in [10^-4, 10^9) are
// written in fixed notation ("-0.25", "1234.5", "0.0001"); others in scientific with at least
// two exponent digits ("1e-30", "1.5e-05", "-3.5e12"). Both zeros are written "0". `out` needs
// room for kMaxFloatChars characters (the writer may scribble past the end it returns, within
// that room); returns the end of what was written. x must be finite.
namespace cg {

inline constexpr int kMaxFloatChars = 32;

char* format_float(char* out, float x);

}  // namespace cg
