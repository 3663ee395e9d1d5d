// The summary of a series of frame times that `shadelab bench` reports.
#include <gtest/gtest.h>

#include "bench/bench.h"

namespace shadelab {
namespace {

// glmark2's FrameTime is a mean; the bench sets its own mean beside it, and a median beside that.
TEST(Bench, SpreadHasMedianMeanMinAndMax) {
    const Spread s = spread({3.0, 1.0, 10.0, 2.0});
    EXPECT_DOUBLE_EQ(s.median, 2.5);  // the middle two of 1, 2, 3, 10
    EXPECT_DOUBLE_EQ(s.mean, 4.0);    // 16 / 4: one slow frame pulls the mean, not the median
    EXPECT_DOUBLE_EQ(s.min, 1.0);
    EXPECT_DOUBLE_EQ(s.max, 10.0);
}

TEST(Bench, SpreadOfNothingIsZero) {
    const Spread s = spread({});
    EXPECT_EQ(s.median, 0.0);
    EXPECT_EQ(s.mean, 0.0);
}

} // namespace
} // namespace shadelab
