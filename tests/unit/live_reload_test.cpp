#include <gtest/gtest.h>

#include "view/live_reload.hpp"

namespace {

using cg::view::LiveReload;

TEST(LiveReload, waits_for_the_files_to_settle_then_reloads_once) {
  LiveReload r(0.1, 0.5);
  EXPECT_FALSE(r.due(0.0));
  r.file_changed(1.0);
  r.file_changed(1.02);  // an editor's second write
  EXPECT_TRUE(r.pending());
  EXPECT_FALSE(r.due(1.1));
  EXPECT_TRUE(r.due(1.13));
  r.succeeded();
  EXPECT_FALSE(r.due(5.0));
  EXPECT_EQ(r.outcomes(), 1);
}

TEST(LiveReload, a_burst_that_never_settles_still_reloads_in_time) {
  LiveReload r(0.1, 0.5);
  double t = 0.0;
  for (; t < 0.49; t += 0.05) {
    r.file_changed(t);
    ASSERT_FALSE(r.due(t));
  }
  r.file_changed(t);
  EXPECT_TRUE(r.due(0.5)) << "at most `latest` after the first change";
}

TEST(LiveReload, a_failure_keeps_its_message_until_a_load_succeeds) {
  LiveReload r;
  r.file_changed(0.0);
  r.failed("scene.xml:3: unknown light type \"laser\"");
  EXPECT_TRUE(r.broken());
  EXPECT_EQ(r.error(), "scene.xml:3: unknown light type \"laser\"");
  r.file_changed(1.0);
  r.failed("scene.xml:3: unknown light type \"laser\"");  // a retry that changes nothing
  EXPECT_EQ(r.outcomes(), 1) << "the same failure again shows nothing new";
  r.file_changed(1.5);
  r.failed("scene.xml:4: another mistake");
  EXPECT_EQ(r.error(), "scene.xml:4: another mistake");
  r.file_changed(2.0);
  r.succeeded();
  EXPECT_FALSE(r.broken());
  EXPECT_EQ(r.error(), "");
  EXPECT_EQ(r.outcomes(), 3);
}

}  // namespace
