#include "support/limits.hpp"

#include <unistd.h>

namespace cg::test {

bool memory_limit_applies() {
#ifdef CG_SANITIZED
  return false;
#else
  return access("/usr/bin/prlimit", X_OK) == 0;
#endif
}

std::vector<std::string> with_limits(const std::vector<std::string>& argv, int seconds, std::uint64_t max_bytes) {
  std::vector<std::string> out;
  if (access("/usr/bin/timeout", X_OK) == 0) out = {"/usr/bin/timeout", "-k", "5", std::to_string(seconds)};
  if (memory_limit_applies()) out.insert(out.end(), {"/usr/bin/prlimit", "--as=" + std::to_string(max_bytes)});
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

}  // namespace cg::test
