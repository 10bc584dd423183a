// Float formatting: libfmt's Dragonbox finds the shortest decimal that reads back exactly (its
// digits and exponent); the layout below writes them. Measured against the exact-integer
// formatter this file held before (bench/float_text_bench.cpp): about 21 against 29 ns a float,
// and fmt's own format_to("{}") at about 32 ns (its generic layout costs more than Dragonbox).
#include "cg/float_text.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace cg {

namespace {

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

constexpr std::uint32_t kPow10[] = {1,      10,      100,      1000,      10000,
                                    100000, 1000000, 10000000, 100000000, 1000000000};

// Decimal digits of n (n < 10^10).
int digit_count(std::uint32_t n) {
  const int guess = ((32 - __builtin_clz(n | 1u)) * 1233) >> 12;  // floor(log10) or one below
  return guess + (n >= kPow10[guess] ? 1 : 0);
}

// Writes the last `count` digits of n, zero-padded, so that they end at `end`. Stores only
// (digits staged elsewhere and copied would stall on store forwarding).
void digits_ending_at(char* end, std::uint32_t n, int count) {
  for (; count >= 2; count -= 2) {
    const std::uint32_t rest = n / 100u;
    end -= 2;
    std::memcpy(end, kDigitPairs + 2 * (n - rest * 100u), 2);
    n = rest;
  }
  if (count) end[-1] = static_cast<char>('0' + n % 10u);
}

}  // namespace

char* format_float(char* out, float x) {
  if (x == 0.0f) {
    *out++ = '0';
    return out;
  }
  // Dragonbox: x = significand * 10^exponent, the significand shortest (at most 9 digits for a
  // float) and without trailing zeros (fmt::detail, but the same call from fmt 8 to 11).
  const auto decimal = fmt::detail::dragonbox::to_decimal(x);
  *out = '-';
  out += std::signbit(x) ? 1 : 0;
  const std::uint32_t digits = decimal.significand;
  const int n = digit_count(digits);
  const int point = n + decimal.exponent;  // |x| = 0.DIGITS * 10^point

  if (point <= 0 && point >= -3) {  // 0.00ddd
    std::memcpy(out, "0.000", 5);
    out += 2 - point;
    digits_ending_at(out + n, digits, n);
    return out + n;
  }
  if (point > 0 && point < n) {  // dd.ddd
    const int fraction = n - point;
    const std::uint32_t whole = digits / kPow10[fraction];
    digits_ending_at(out + point, whole, point);
    out[point] = '.';
    digits_ending_at(out + n + 1, digits - whole * kPow10[fraction], fraction);
    return out + n + 1;
  }
  if (point >= n && point <= 9) {  // ddd000
    digits_ending_at(out + n, digits, n);
    std::memcpy(out + n, "000000000", 9);
    return out + point;
  }
  // d.ddde-xx (two exponent digits at least, as printf and std::to_chars write them)
  const std::uint32_t lead = digits / kPow10[n - 1];
  *out++ = static_cast<char>('0' + lead);
  if (n > 1) {
    *out++ = '.';
    digits_ending_at(out + n - 1, digits - lead * kPow10[n - 1], n - 1);
    out += n - 1;
  }
  int e10 = point - 1;
  *out++ = 'e';
  if (e10 < 0) *out++ = '-', e10 = -e10;
  std::memcpy(out, kDigitPairs + 2 * e10, 2);  // |e10| <= 45 for a float
  return out + 2;
}

}  // namespace cg
