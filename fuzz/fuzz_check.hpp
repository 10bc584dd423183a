#pragma once
// Checks shared by the fuzz targets. A failed check prints the condition and aborts, which
// libFuzzer reports as a crash and saves as a reproducer.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <glm/glm.hpp>

#include "cg/mesh.hpp"

#define CG_FUZZ_CHECK(condition)                                                             \
  do {                                                                                       \
    if (!(condition)) {                                                                      \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #condition);     \
      std::abort();                                                                          \
    }                                                                                        \
  } while (0)

namespace cg::fuzz {

template <int N>
bool finite(const glm::vec<N, float>& v) {
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// The invariants of cg/mesh.hpp, plus finite numbers everywhere.
inline void check_mesh(const Mesh& mesh) {
  if (mesh.indexed()) {
    CG_FUZZ_CHECK(mesh.indices.size() % 3 == 0);
    for (std::uint32_t i : mesh.indices) CG_FUZZ_CHECK(i < mesh.vertices.size());
  } else {
    CG_FUZZ_CHECK(mesh.vertices.size() % 3 == 0);
  }
  CG_FUZZ_CHECK(mesh.attributes & kPosition);
  for (const Vertex& v : mesh.vertices)
    CG_FUZZ_CHECK(finite(v.position) && finite(v.normal) && finite(v.uv));
}

}  // namespace cg::fuzz
