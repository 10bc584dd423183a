// The float formatter common/src/float_text.cpp held before libfmt's Dragonbox replaced it (exact
// 64-bit integer arithmetic against the rounding interval), kept only so that
// bench_float_text_bench can compare the two. Not linked into the tools.
#include "cg/float_text.hpp"  // kMaxFloatChars

#include <charconv>
#include <cstdint>
#include <cstring>

namespace cg::bench {

namespace {


constexpr std::uint64_t kPow10[] = {1ull,
                                    10ull,
                                    100ull,
                                    1000ull,
                                    10000ull,
                                    100000ull,
                                    1000000ull,
                                    10000000ull,
                                    100000000ull,
                                    1000000000ull,
                                    10000000000ull,
                                    100000000000ull,
                                    1000000000000ull,
                                    10000000000000ull,
                                    100000000000000ull,
                                    1000000000000000ull,
                                    10000000000000000ull};

// 10^k as doubles for k = -8 .. 8 (index k + 8), to find a value's decimal exponent.
constexpr double kPow10Double[] = {1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1e0,
                                   1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8};

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// Writes the decimal digits of n right-aligned, ending at `end`; returns where they begin.
char* digits_before(char* end, std::uint64_t n) {
  char* p = end;
  while (n >= 100) {
    const unsigned pair = static_cast<unsigned>(n % 100);
    n /= 100;
    p -= 2;
    std::memcpy(p, kDigitPairs + 2 * pair, 2);
  }
  if (n >= 10) {
    p -= 2;
    std::memcpy(p, kDigitPairs + 2 * n, 2);
  } else {
    *--p = static_cast<char>('0' + n);
  }
  return p;
}

// Writes n * 10^-point in fixed notation (n > 0).
char* write_fixed(char* out, std::uint64_t n, int point) {
  char tmp[24];
  char* const end = tmp + sizeof tmp;
  const char* first = digits_before(end, n);
  const int digits = static_cast<int>(end - first);
  if (point <= 0) {
    std::memcpy(out, first, static_cast<std::size_t>(digits));
    out += digits;
    for (int k = 0; k < -point; ++k) *out++ = '0';
    return out;
  }
  if (point >= digits) {
    *out++ = '0';
    *out++ = '.';
    for (int k = 0; k < point - digits; ++k) *out++ = '0';
    std::memcpy(out, first, static_cast<std::size_t>(digits));
    return out + digits;
  }
  const int whole = digits - point;
  std::memcpy(out, first, static_cast<std::size_t>(whole));
  out += whole;
  *out++ = '.';
  std::memcpy(out, first + whole, static_cast<std::size_t>(point));
  return out + point;
}

}  // namespace

char* exact_format_float(char* out, float x) {
  if (x == 0.0f) {
    *out++ = '0';
    return out;
  }
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int e = static_cast<int>((bits >> 23) & 0xffu) - 127;  // |x| in [2^e, 2^(e+1))
  // The fast path needs |x| >= 10^-3 (so 4 * 2^24 * 10^q fits 64 bits) and |x| < 2^24.
  if (e < -10 || e > 23) return std::to_chars(out, out + kMaxFloatChars, x).ptr;

  // |x| = m2 / 2^s exactly, with m2 < 2^24 and s in [0, 33].
  const std::uint64_t m2 = (bits & 0x7fffffu) | 0x800000u;
  const int s = 23 - e;
  const double magnitude = static_cast<double>(m2) / static_cast<double>(std::uint64_t{1} << s);
  int e10 = (e * 78913) >> 18;  // floor(e * log10(2)): the decimal exponent or one below it
  if (magnitude >= kPow10Double[e10 + 1 + 8]) ++e10;
  const int q = 8 - e10;  // |x| * 10^q has 9 digits before the point
  if (q > 11) return std::to_chars(out, out + kMaxFloatChars, x).ptr;
  if (bits >> 31) *out++ = '-';

  // Scaled by 10^q and by D = 2^k (k = s + 2), the float's rounding interval (half an ulp each
  // side; a quarter below when x is a power of two) has integer ends lo4 and hi4, and |x| is X4.
  // A candidate c (in units of 10^-q) lies inside iff lo4 < c D < hi4 (<= when the mantissa is
  // even: round-half-even keeps it at a tie), tested without overflow as bounds on c itself.
  const int k = s + 2;
  const std::uint64_t scale = kPow10[q];
  const std::uint64_t X4 = 4 * m2 * scale;
  const bool binade_bottom = m2 == 0x800000u && e > -126;
  const std::uint64_t lo4 = (4 * m2 - (binade_bottom ? 1 : 2)) * scale;
  const std::uint64_t hi4 = (4 * m2 + 2) * scale;
  const std::uint64_t round_up = (std::uint64_t{1} << k) - 1;
  std::uint64_t min_c, max_c;  // inside iff min_c <= c <= max_c
  if ((m2 & 1u) == 0) {
    min_c = (lo4 + round_up) >> k;  // c D >= lo4
    max_c = hi4 >> k;               // c D <= hi4
  } else {
    min_c = (lo4 >> k) + 1;              // c D > lo4
    max_c = ((hi4 + round_up) >> k) - 1;  // c D < hi4
  }
  const std::uint64_t nine = (X4 + (std::uint64_t{1} << (k - 1))) >> k;

  // The nearest 9-digit decimal always reads back (9 digits suffice for any float); then drop
  // digits while the nearest shorter decimal still lies in the interval. Dividing by the
  // constant 10 (a multiplication) keeps this free of slow divisions.
  if (nine < min_c || nine > max_c) return std::to_chars(out, out + kMaxFloatChars, x).ptr;
  std::uint64_t best = nine, truncated = nine;
  int dropped = 0;
  for (int j = 1; j <= 9; ++j) {
    truncated /= 10;  // floor(nine / 10^j)
    const std::uint64_t rest = nine - truncated * kPow10[j];
    const std::uint64_t n = truncated + (2 * rest >= kPow10[j] ? 1 : 0);  // nearest, halves up
    const std::uint64_t c = n * kPow10[j];
    if (n == 0 || c < min_c || c > max_c) break;
    best = n;
    dropped = j;
  }
  int point = q - dropped;
  while (point > 0 && best % 10 == 0) best /= 10, --point;
  return write_fixed(out, best, point);
}

}  // namespace cg::bench
