#include "scene/leading_number.hpp"

#include "cg/text.hpp"

namespace cg::scene {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::size_t digits_from(std::string_view s, std::size_t i) {
  while (i < s.size() && is_digit(s[i])) ++i;
  return i;
}

std::size_t after_sign(std::string_view s) { return !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0; }

}  // namespace

std::string_view leading_number(std::string_view s, bool integer) {
  const std::size_t start = after_sign(s);
  std::size_t end = digits_from(s, start);
  bool any_digit = end > start;
  if (!integer && end < s.size() && s[end] == '.') {
    const std::size_t fraction_end = digits_from(s, end + 1);
    any_digit = any_digit || fraction_end > end + 1;
    end = fraction_end;
  }
  if (!any_digit) return {};
  if (!integer && end < s.size() && (s[end] == 'e' || s[end] == 'E')) {
    const std::size_t exponent_digits = end + 1 + after_sign(s.substr(end + 1));
    const std::size_t exponent_end = digits_from(s, exponent_digits);
    if (exponent_end > exponent_digits) end = exponent_end;
  }
  return s.substr(0, end);
}

bool atof_reads_otherwise(std::string_view s) {
  const std::string word = to_lower(s.substr(after_sign(s), 3));
  return word == "inf" || word == "nan" || word.starts_with("0x");
}

}  // namespace cg::scene
