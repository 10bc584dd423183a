#pragma once
// Small, fast text helpers shared by every parser: the one number grammar, and the quoting that
// keeps whatever came from the input out of a message's way. No locale, no iostreams.
#include <optional>
#include <string>
#include <string_view>

#include "cg/input_file.hpp"  // read_file() lives there now; included for its old users

namespace cg {

// ---- Numbers: one grammar for every reader ----------------------------------------------------
// A number is the whole of `s` (callers trim first), written in this grammar and nothing else:
//   real     = [sign] (digits ["." [digits]] | "." digits) [("e" | "E") [sign] digits]
//   integer  = [sign] digits
//   sign     = "+" | "-"              (at most one: "+-1", "-+1" and "--1" are not numbers)
// Decimal only: no spaces inside, no hexadecimal, no "inf", "nan" or "infinity". A value beyond
// the type's range is refused (out of range); a value too small for it rounds to the zero of its
// sign, as IEEE reading does ("1e-50" read as a float is 0).
std::optional<float> parse_float(std::string_view s);
std::optional<double> parse_double(std::string_view s);
std::optional<long long> parse_int(std::string_view s);

enum class NumberType { kFloat, kDouble, kInteger };
// Why parse_float / parse_double / parse_int refused `s`, for a message: "not a number", "not a
// finite number" (nan, inf), "out of range (a float holds up to about 3.4e38)", ... Empty when
// `s` is a good number of that type.
std::string why_not_number(std::string_view s, NumberType type);

// ---- Text ------------------------------------------------------------------------------------
std::string_view trim(std::string_view s);
// Lower-cased ASCII copy.
std::string to_lower(std::string_view s);
bool iequals(std::string_view a, std::string_view b);

// ---- Input in messages ------------------------------------------------------------------------
// Anything that comes from a user's input (a value, a name, a path) goes into a message through
// one of these, so a message stays one short line whatever the input holds: control characters
// (newline, ESC) and bytes that are not UTF-8 are written as \xNN, valid UTF-8 is kept, and long
// text is cut.

// `"value"` in quotes, cut after 40 bytes ("...").
std::string quoted(std::string_view value);
// A name as written in the input (an element or attribute name): escaped, cut after 40 bytes,
// no quotes.
std::string shown_name(std::string_view name);
// A file path, for `path:line:` places and "wrote PATH": escaped, and past 160 bytes cut in the
// middle so the start and the file name both stay. SourcePos::str() applies it to every place.
std::string shown_path(std::string_view path);
// A whole message made safe for a terminal as one line: escaped as above, cut after
// kMaxMessageBytes. The programs print every error and warning through it, a last guard behind
// the quoting at the source.
inline constexpr std::size_t kMaxMessageBytes = 2000;
std::string message_line(std::string_view message);

// 99990 -> "99 990" (groups of three, for counts in messages).
std::string grouped(unsigned long long n);

}  // namespace cg
