#pragma once
// The part of a value that C's atof (or atoi) would read: optional sign, digits, for a float an
// optional fraction and an exponent that has digits. Course engines read scene numbers that way,
// so "150'" is 150 and "1/1.39" is 1 there.
#include <string_view>

namespace cg::scene {

// The longest prefix of `s` in that grammar; empty when `s` does not start with a digit (after a
// sign, and for a float a point): atof reads such text as 0.
std::string_view leading_number(std::string_view s, bool integer);

// True when `s` starts (after a sign) with "inf", "nan" or "0x" in any case: atof reads a value
// that is not finite, or hexadecimal, which no scene means; such text stays an error.
bool atof_reads_otherwise(std::string_view s);

}  // namespace cg::scene
