#include <gtest/gtest.h>

#include "view/frame_times.hpp"

namespace {

using cg::view::FrameTimes;

TEST(FrameTimes, fps_is_frames_over_their_total_time) {
  FrameTimes t;
  EXPECT_EQ(t.fps(), 0.0);
  for (int i = 0; i < 10; ++i) t.add(0.02);
  for (int i = 0; i < 10; ++i) t.add(0.03);
  EXPECT_NEAR(t.fps(), 20.0 / 0.5, 1e-9);
  EXPECT_NEAR(t.max_milliseconds(), 30.0, 1e-9);
}

TEST(FrameTimes, keeps_the_latest_frames_oldest_first) {
  FrameTimes t;
  for (std::size_t i = 0; i < FrameTimes::kCapacity + 5; ++i) t.add(0.001 * static_cast<double>(i));
  std::array<float, FrameTimes::kCapacity> ms{};
  ASSERT_EQ(t.milliseconds(ms), FrameTimes::kCapacity);
  EXPECT_FLOAT_EQ(ms.front(), 5.0f);
  EXPECT_FLOAT_EQ(ms.back(), static_cast<float>(FrameTimes::kCapacity + 4));
  EXPECT_EQ(t.count(), FrameTimes::kCapacity);
}

}  // namespace
