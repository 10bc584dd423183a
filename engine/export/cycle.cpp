#include "export/cycle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>

namespace cg::gltf_export {

namespace {

struct Fraction {
  std::uint64_t numerator = 0;
  std::uint64_t denominator = 1;
};

constexpr std::uint64_t kMaxDenominator = 10000;
constexpr double kBlenderFps = 24.0;  // Blender's default frame rate, at which its importer keys

std::optional<Fraction> as_fraction(double value) {
  for (std::uint64_t q = 1; q <= kMaxDenominator; ++q) {
    const double scaled = value * static_cast<double>(q);
    if (scaled > 1e15) return std::nullopt;
    const double nearest = std::round(scaled);
    if (nearest >= 1.0 && std::abs(scaled - nearest) <= 1e-9 * scaled)
      return Fraction{static_cast<std::uint64_t>(nearest), q};
  }
  return std::nullopt;
}

// lcm(a, b), or nullopt past `limit`.
std::optional<std::uint64_t> bounded_lcm(std::uint64_t a, std::uint64_t b, std::uint64_t limit) {
  const std::uint64_t g = std::gcd(a, b);
  const std::uint64_t step = a / g;
  if (step != 0 && b > limit / step) return std::nullopt;
  return step * b;
}

std::string seconds_text(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

}  // namespace

Cycle common_cycle(const std::vector<double>& periods, double max_seconds) {
  Cycle cycle;
  if (periods.empty()) return cycle;
  const double longest = *std::max_element(periods.begin(), periods.end());
  // The common denominator of every period's fraction, then the lcm of the scaled numerators.
  std::vector<Fraction> fractions;
  std::uint64_t denominator = 1;
  bool rational = true;
  for (double p : periods) {
    const std::optional<Fraction> f = as_fraction(p);
    if (!f) {
      rational = false;
      break;
    }
    fractions.push_back(*f);
    denominator = std::lcm(denominator, f->denominator);
    if (denominator > kMaxDenominator * kMaxDenominator) {
      rational = false;
      break;
    }
  }
  if (rational) {
    const double limit_scaled = max_seconds * static_cast<double>(denominator);
    const auto limit = static_cast<std::uint64_t>(std::min(limit_scaled, 1e18));
    std::optional<std::uint64_t> lcm = 1;
    for (const Fraction& f : fractions) {
      lcm = bounded_lcm(*lcm, f.numerator * (denominator / f.denominator), limit);
      if (!lcm) break;
    }
    if (lcm) {
      cycle.seconds = static_cast<double>(*lcm) / static_cast<double>(denominator);
      return cycle;
    }
  }
  cycle.seconds = longest;
  cycle.common = false;
  std::size_t misfits = 0;
  for (double p : periods) {
    const double laps = longest / p;
    if (std::abs(laps - std::round(laps)) > 1e-9 * laps) ++misfits;
  }
  cycle.note = "the periods' least common multiple is more than " + seconds_text(max_seconds) +
               " s (or they have none), so the animation repeats every " + seconds_text(longest) +
               " s (the longest period) and " + std::to_string(misfits) + " of " + std::to_string(periods.size()) +
               " motions jump back to their start at each repeat";
  return cycle;
}

LoopLength loop_laps(double period, double horizon, double drift_laps, int max_laps) {
  LoopLength best{1, std::numeric_limits<double>::infinity()};
  for (int n = 1; n <= std::max(max_laps, 1); ++n) {
    const double length = n * period;
    const double stored = static_cast<double>(static_cast<float>(length));
    const double frames = static_cast<double>(static_cast<float>(stored * kBlenderFps)) / kBlenderFps;
    // Each repeat is off by (stored - length); over the horizon, horizon / length repeats.
    const double off = std::max(std::abs(stored - length), std::abs(frames - length));
    const double drift = horizon / length * off / period;
    if (drift < best.drift_laps) best = {n, drift};
    if (drift <= drift_laps) return best;
  }
  return best;
}

}  // namespace cg::gltf_export
