#pragma once
// Limits for runs of the real executables on hostile input: a time limit that kills a hang, and
// a cap on address space that turns an unbounded allocation into a failure. They are limits, not
// measurements: a run inside them passes however long it took.
#include <cstdint>
#include <string>
#include <vector>

namespace cg::test {

// True when `with_limits` also caps memory: prlimit(1) exists and the build is not sanitized
// (AddressSanitizer reserves terabytes of address space for its shadow).
bool memory_limit_applies();

// `argv` wrapped so that the run is killed after `seconds` (exit status 124) and, where
// memory_limit_applies(), cannot map more than `max_bytes`.
std::vector<std::string> with_limits(const std::vector<std::string>& argv, int seconds, std::uint64_t max_bytes);

// Address space every hostile-input run gets: the engine with Mesa's llvmpipe needs about
// 400 MiB; the refused inputs once took 2-4 GiB.
inline constexpr std::uint64_t kHostileRunBytes = std::uint64_t{1} << 30;

}  // namespace cg::test
