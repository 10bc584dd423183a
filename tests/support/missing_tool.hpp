#pragma once
// A test that cannot run here for want of a tool (node, chromium, ffmpeg, Xvfb, xdotool,
// script(1)) or of the staff's scenes (../shared/official) skips, saying why. Where CI=true (as
// CI runs the suite, with everything installed) it fails instead, saying the same, so that a CI
// machine that lost a tool cannot pass by skipping.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "support/paths.hpp"

namespace cg::test {

// True where the environment has CI=true: missing tools are failures there.
inline bool missing_tools_fail() {
  const char* ci = std::getenv("CI");
  return ci && std::strcmp(ci, "true") == 0;
}

}  // namespace cg::test

// CG_SKIP_MISSING(why): skips the test, saying `why` ("ffmpeg is not installed (...)"), or where
// CI=true fails it with the same words. Returns from the function, as GTEST_SKIP() does.
#define CG_SKIP_MISSING(why)                                                        \
  do {                                                                              \
    const std::string cg_missing_why_ = (why);                                      \
    if (::cg::test::missing_tools_fail())                                           \
      GTEST_FAIL() << "CI=true, so this fails instead of skipping: " << cg_missing_why_; \
    GTEST_SKIP() << cg_missing_why_;                                                \
  } while (0)

// Skips (or, where CI=true, fails) a test that reads the staff's scenes where they are absent.
#define CG_SKIP_WITHOUT_OFFICIAL()                                                  \
  do {                                                                              \
    if (!::cg::test::official_available())                                          \
      CG_SKIP_MISSING("the staff's scenes are not at " + ::cg::test::official_dir() + \
                      " (../shared/official beside the project)");                  \
  } while (0)
