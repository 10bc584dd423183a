#include <vector>

#include <gtest/gtest.h>

#include "cg/catmull_rom.hpp"

namespace {

const std::vector<glm::vec3> kSquare = {{0, 0, 4}, {4, 0, 0}, {0, 0, -4}, {-4, 10, 0}};

TEST(CatmullRom, passes_through_every_control_point_at_k_over_n) {
  for (std::size_t k = 0; k < kSquare.size(); ++k) {
    const auto s = cg::catmull_rom_loop(kSquare, static_cast<double>(k) / kSquare.size());
    EXPECT_NEAR(s.position.x, kSquare[k].x, 1e-5);
    EXPECT_NEAR(s.position.y, kSquare[k].y, 1e-5);
    EXPECT_NEAR(s.position.z, kSquare[k].z, 1e-5);
  }
}

TEST(CatmullRom, tangent_is_continuous_at_the_joins) {
  const double eps = 1e-7;
  for (std::size_t k = 0; k < kSquare.size(); ++k) {
    const double t = static_cast<double>(k) / kSquare.size();
    const auto before = cg::catmull_rom_loop(kSquare, t - eps);
    const auto after = cg::catmull_rom_loop(kSquare, t + eps);
    EXPECT_LT(glm::length(before.derivative - after.derivative), 1e-3 * glm::length(after.derivative))
        << "join " << k;
  }
}

TEST(CatmullRom, derivative_matches_finite_difference) {
  for (double t : {0.1, 0.33, 0.6, 0.9}) {
    const double h = 1e-4;
    const auto a = cg::catmull_rom_loop(kSquare, t - h), b = cg::catmull_rom_loop(kSquare, t + h);
    const glm::vec3 numeric = (b.position - a.position) / static_cast<float>(2 * h);
    const auto s = cg::catmull_rom_loop(kSquare, t);
    EXPECT_LT(glm::length(numeric - s.derivative), 1e-2f * glm::length(s.derivative)) << t;
  }
}

TEST(CatmullRom, parameter_wraps_modulo_one) {
  const auto a = cg::catmull_rom_loop(kSquare, 0.3), b = cg::catmull_rom_loop(kSquare, 7.3);
  EXPECT_LT(glm::length(a.position - b.position), 1e-4f);
  const auto c = cg::catmull_rom_loop(kSquare, -0.7);
  EXPECT_LT(glm::length(a.position - c.position), 1e-4f);
}

}  // namespace
