#pragma once
// std::from_chars for float and double, which the libc++ of Debian's emscripten (3.1.6, libc++
// 14) lacks: force-included (-include) into every source of the scene module, so that the
// project's number reading (common/src/text.cpp) compiles and reads numbers as it does natively.
//
// Contract, as the standard's general format: an optional '-' (no '+', no leading spaces), then
// digits with an optional point and at least one digit, then an optional exponent; or "inf",
// "infinity", "nan", "nan(chars)" in any case. No match: errc::invalid_argument, `first`
// returned. A value beyond the type's range (overflow, or underflow to zero or a subnormal, as
// strtod reports it): errc::result_out_of_range, `value` untouched. Otherwise the value strtod
// rounds to (correctly rounded; the module runs in the "C" locale only). Declared in std because
// the calling code names std::from_chars; only this module's build sees it.
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace cg::wasm_compat {

inline bool starts_with_word(const char* p, const char* last, const char* word) {
  for (; *word != '\0'; ++p, ++word)
    if (p == last || std::tolower(static_cast<unsigned char>(*p)) != *word) return false;
  return true;
}

template <typename T>
std::from_chars_result read_real(const char* first, const char* last, T& value) {
  const char* p = first;
  const bool negative = p != last && *p == '-';
  if (negative) ++p;
  if (starts_with_word(p, last, "inf")) {
    p += starts_with_word(p, last, "infinity") ? 8 : 3;
    value = negative ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity();
    return {p, std::errc()};
  }
  if (starts_with_word(p, last, "nan")) {
    p += 3;
    if (p != last && *p == '(') {
      const char* q = p + 1;
      while (q != last && (std::isalnum(static_cast<unsigned char>(*q)) || *q == '_')) ++q;
      if (q != last && *q == ')') p = q + 1;
    }
    value = negative ? -std::numeric_limits<T>::quiet_NaN() : std::numeric_limits<T>::quiet_NaN();
    return {p, std::errc()};
  }
  auto digits = [&] {
    const char* start = p;
    while (p != last && std::isdigit(static_cast<unsigned char>(*p))) ++p;
    return p != start;
  };
  bool any = digits();
  if (p != last && *p == '.') {
    ++p;
    any = digits() || any;
  }
  if (!any) return {first, std::errc::invalid_argument};
  if (p != last && (*p == 'e' || *p == 'E')) {
    const char* mark = p++;
    if (p != last && (*p == '+' || *p == '-')) ++p;
    if (!digits()) p = mark;
  }
  const std::string text(first, p);
  errno = 0;
  T read{};
  if constexpr (std::is_same_v<T, float>)
    read = std::strtof(text.c_str(), nullptr);
  else
    read = std::strtod(text.c_str(), nullptr);
  if (errno == ERANGE) return {p, std::errc::result_out_of_range};
  value = read;
  return {p, std::errc()};
}

}  // namespace cg::wasm_compat

namespace std {
inline from_chars_result from_chars(const char* first, const char* last, float& value) {
  return cg::wasm_compat::read_real(first, last, value);
}
inline from_chars_result from_chars(const char* first, const char* last, double& value) {
  return cg::wasm_compat::read_real(first, last, value);
}
}  // namespace std
