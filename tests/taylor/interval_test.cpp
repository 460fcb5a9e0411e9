// Placeholder replaced by the full suite.
#include <gtest/gtest.h>
#include <sipline/taylor.hpp>
TEST(Interval, Smoke) { EXPECT_TRUE(sipline::contains(sipline::Interval(1.0, 2.0), 1.5)); }
