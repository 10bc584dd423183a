#include "cg/text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace cg {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The shape of a decimal number in the grammar of text.hpp.
struct Decimal {
  bool valid = false;
  bool negative = false;
  // Decimal exponent of the first significant digit (1.5 -> 0, 0.02 -> -2, 300 -> 2); only
  // meaningful when `zero` is false. Clamped far outside any type's range.
  long long magnitude = 0;
  bool zero = true;  // every digit is 0
};

Decimal scan_decimal(std::string_view s, bool integer_only) {
  Decimal d;
  std::size_t i = 0;
  const std::size_t n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) d.negative = s[i++] == '-';
  long long first_significant = 0;  // position (power of ten) of the first non-zero digit
  long long position = -1;          // power of ten of the digit at i, known after the integer part
  const std::size_t int_begin = i;
  while (i < n && is_digit(s[i])) ++i;
  const std::size_t int_digits = i - int_begin;
  for (std::size_t k = int_begin; k < i; ++k)
    if (s[k] != '0') {
      d.zero = false;
      first_significant = static_cast<long long>(i - k) - 1;
      break;
    }
  std::size_t frac_digits = 0;
  if (!integer_only && i < n && s[i] == '.') {
    ++i;
    const std::size_t frac_begin = i;
    while (i < n && is_digit(s[i])) ++i;
    frac_digits = i - frac_begin;
    for (std::size_t k = frac_begin; k < i && d.zero; ++k, --position)
      if (s[k] != '0') {
        d.zero = false;
        first_significant = position;
      }
  }
  if (int_digits + frac_digits == 0) return d;
  long long exponent = 0;
  if (!integer_only && i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool negative_exponent = false;
    if (i < n && (s[i] == '+' || s[i] == '-')) negative_exponent = s[i++] == '-';
    const std::size_t exp_begin = i;
    for (; i < n && is_digit(s[i]); ++i)
      if (exponent < 1'000'000'000) exponent = exponent * 10 + (s[i] - '0');
    if (i == exp_begin) return d;
    if (negative_exponent) exponent = -exponent;
  }
  if (i != n) return d;
  d.valid = true;
  d.magnitude = first_significant + exponent;
  return d;
}

// Removes one leading '+' (from_chars takes '-' but not '+'); false when nothing follows it or
// a second sign does ("+-1").
bool strip_plus(std::string_view& s) {
  if (s.empty()) return false;
  if (s.front() != '+') return true;
  s.remove_prefix(1);
  return !s.empty() && s.front() != '+' && s.front() != '-';
}

// std::from_chars reads exactly this grammar once a '+' is stripped and a second sign refused,
// except that it also takes "inf" and "nan" (refused below as not finite), so the grammar is
// checked only on the rare path where from_chars says "out of range": to tell a value too small
// (rounded to zero) from one too large. (Checking every number first cost about 40 % of a model
// read.)
template <typename T>
std::optional<T> parse_real(std::string_view s) {
  const std::string_view text = s;
  if (!strip_plus(s)) return std::nullopt;
  T value{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc() && end == s.data() + s.size()) {
    if (!std::isfinite(value)) return std::nullopt;
    return value;
  }
  if (ec == std::errc::result_out_of_range) {
    const Decimal d = scan_decimal(text, false);
    if (d.valid && !d.zero && d.magnitude < 0) return d.negative ? -T(0) : T(0);  // too small: rounds to zero
  }
  return std::nullopt;
}

// "nan", "-inf", "Infinity", "nan(0x7)": what C would read as a non-finite value.
bool names_non_finite(std::string_view s) {
  if (!s.empty() && (s.front() == '+' || s.front() == '-')) s.remove_prefix(1);
  const std::string t = to_lower(s);
  return t == "inf" || t == "infinity" || t.starts_with("nan");
}

}  // namespace

std::optional<float> parse_float(std::string_view s) { return parse_real<float>(s); }
std::optional<double> parse_double(std::string_view s) { return parse_real<double>(s); }

std::optional<long long> parse_int(std::string_view s) {
  if (!strip_plus(s)) return std::nullopt;
  long long value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

std::string why_not_number(std::string_view s, NumberType type) {
  switch (type) {
    case NumberType::kFloat:
      if (parse_float(s)) return {};
      break;
    case NumberType::kDouble:
      if (parse_double(s)) return {};
      break;
    case NumberType::kInteger:
      if (parse_int(s)) return {};
      if (scan_decimal(s, true).valid) return "out of range (a whole number here holds at most 19 digits)";
      if (scan_decimal(s, false).valid) return "not a whole number";
      return names_non_finite(s) ? "not a finite number" : "not a number";
  }
  if (names_non_finite(s)) return "not a finite number";
  if (!scan_decimal(s, false).valid) return "not a number";
  return type == NumberType::kFloat ? "out of range (a float holds up to about 3.4e38)"
                                    : "out of range (a double holds up to about 1.8e308)";
}

std::string_view trim(std::string_view s) {
  const char* ws = " \t\r\n\f\v";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::string to_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

namespace {

// Length of the valid UTF-8 sequence starting at s[i], or 0 if the bytes there are not one
// (overlong forms and surrogates included).
std::size_t utf8_sequence(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  const std::size_t n = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xC2 && c <= 0xDF ? 2 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  const unsigned char c1 = byte(i + 1);
  if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 >= 0xA0) || (c == 0xF0 && c1 < 0x90) ||
      (c == 0xF4 && c1 >= 0x90))
    return 0;
  return n;
}

// Escapes `value` (see text.hpp) until the output would pass `max_out` bytes; returns how many
// input bytes went in.
std::size_t escape_into(std::string& out, std::string_view value, std::size_t max_out) {
  std::size_t i = 0;
  while (i < value.size()) {
    const unsigned char c = static_cast<unsigned char>(value[i]);
    std::size_t n = 1;
    if (c >= 0x80) n = utf8_sequence(value, i);
    if (n > 1) {
      if (out.size() + n > max_out) break;
      out.append(value.substr(i, n));
      i += n;
      continue;
    }
    if (c < 0x20 || c == 0x7f || c >= 0x80) {
      if (out.size() + 4 > max_out) break;
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      if (out.size() + 1 > max_out) break;
      out += static_cast<char>(c);
    }
    ++i;
  }
  return i;
}

// The unit (a valid UTF-8 sequence, or one byte) that ends at `end`: returns its start and sets
// `out_bytes` to its size once escaped. The same units escape_into() sees, walked backwards.
std::size_t unit_before(std::string_view s, std::size_t end, std::size_t& out_bytes) {
  for (std::size_t back = 2; back <= 4 && back <= end; ++back)
    if (utf8_sequence(s, end - back) == back) {
      out_bytes = back;
      return end - back;
    }
  const unsigned char c = static_cast<unsigned char>(s[end - 1]);
  out_bytes = c < 0x20 || c >= 0x7f ? 4 : 1;
  return end - 1;
}

std::string escaped_cut(std::string_view value, std::size_t max_bytes) {
  std::string out;
  if (escape_into(out, value, max_bytes) < value.size()) out += "...";
  return out;
}

}  // namespace

std::string quoted(std::string_view value) {
  std::string out(1, '"');
  out += escaped_cut(value, 40);
  out += '"';
  return out;
}

std::string shown_name(std::string_view name) { return escaped_cut(name, 40); }

std::string shown_path(std::string_view path) {
  constexpr std::size_t kMax = 160, kHead = 60, kTail = kMax - kHead - 3;
  std::string head;
  const std::size_t head_end = escape_into(head, path, kMax);
  if (head_end == path.size()) return head;
  // Too long: the first kHead bytes, "...", and the end (where the file name is).
  head.clear();
  const std::size_t kept = escape_into(head, path, kHead);
  std::size_t tail_start = path.size(), tail_bytes = 0;
  while (tail_start > kept) {
    std::size_t unit = 0;
    const std::size_t start = unit_before(path, tail_start, unit);
    if (tail_bytes + unit > kTail) break;
    tail_bytes += unit;
    tail_start = start;
  }
  std::string tail;
  escape_into(tail, path.substr(tail_start), kTail);
  return head + "..." + tail;
}

std::string message_line(std::string_view message) { return escaped_cut(message, kMaxMessageBytes); }

std::string grouped(unsigned long long n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ' ';
    out += digits[i];
  }
  return out;
}

}  // namespace cg
