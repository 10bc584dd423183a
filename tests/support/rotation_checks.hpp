#pragma once
// Checks on rotation matrices shared by the animation tests.
#include <cmath>

#include <glm/glm.hpp>

namespace cg::test {

// Unit, mutually orthogonal columns and determinant +1 (right-handed: no mirror), within `tol`.
inline bool orthonormal(const glm::mat3& m, float tol) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(glm::length(m[i]) - 1.0f) > tol) return false;
    for (int j = i + 1; j < 3; ++j)
      if (std::abs(glm::dot(m[i], m[j])) > tol) return false;
  }
  return std::abs(glm::determinant(m) - 1.0f) < tol;
}

}  // namespace cg::test
