#include <gtest/gtest.h>
TEST(Placeholder, cli_suite_builds) { SUCCEED(); }
