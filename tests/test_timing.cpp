// When `compare` stops timing a configuration, and the order statistics it reads: on frame times made
// by hand, never on a clock.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "compare/timing.h"

namespace shadelab {
namespace {

TEST(TimingQuantile, InterpolatesBetweenOrderStatistics) {
    const std::vector<double> v = {4, 1, 3, 2};  // in no order
    EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
    EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(quantile(v, 1.0), 4.0);
    EXPECT_DOUBLE_EQ(quantile(v, 0.1), 1.3);  // a tenth of the way from rank 0 to rank 3
    EXPECT_DOUBLE_EQ(quantile(v, 0.9), 3.7);
    EXPECT_DOUBLE_EQ(quantile({7, 1, 5}, 0.5), 5.0);
    EXPECT_EQ(quantile({}, 0.5), 0.0);
}

// P(low <= B < high) for B ~ Binomial(n, q), the number of values below the true q-th quantile: the
// chance that the order statistics of ranks low and high enclose it.
double coverage(size_t n, double q, size_t low, size_t high) {
    double p = 0;
    for (size_t i = low; i < high; ++i)
        p += std::exp(std::lgamma(double(n) + 1) - std::lgamma(double(i) + 1) - std::lgamma(double(n - i) + 1) + double(i) * std::log(q) +
                      double(n - i) * std::log(1 - q));
    return p;
}

TEST(TimingQuantileInterval, CoversTheQuantileAtLeast95PercentAndNotMuchMore) {
    for (double q : {0.5, 0.1}) {
        const size_t first = q == 0.5 ? 8 : 53;  // the fewest values with an interval inside them
        EXPECT_EQ(quantile_interval(first - 1, q).low, 0u) << q;
        for (size_t n = first; n <= 3000; ++n) {
            const Ranks r = quantile_interval(n, q);
            ASSERT_GE(r.low, 1u) << q << " " << n;
            ASSERT_LE(r.high, n) << q << " " << n;
            EXPECT_GE(coverage(n, q, r.low, r.high), 0.95) << q << " " << n;
            // Rounded outwards by at most a rank a side: one rank narrower each side covers less than
            // 98% (a 99% interval would not).
            EXPECT_LT(coverage(n, q, r.low + 1, r.high - 1), 0.98) << q << " " << n;
        }
    }
    EXPECT_EQ(quantile_interval(100, 0.5).low + quantile_interval(100, 0.5).high, 101u);  // symmetric about the median
}

TEST(TimingQuantileSpread, HalfTheIntervalOverTheQuantile) {
    EXPECT_TRUE(std::isinf(quantile_spread(std::vector<double>(7, 1.0), 0.5)));
    EXPECT_EQ(quantile_spread(std::vector<double>(8, 1.0), 0.5), 0.0);
    // 100 values 1..100, in reverse. The median, 50.5, between ranks 40 and 61 (1.96 * 5 = 9.8 either
    // side of 50 and 51); the 10th percentile, 10.9, between ranks 4 and 17 (1.96 * 3 = 5.88 either
    // side of 10 and 11).
    std::vector<double> v;
    for (int i = 100; i >= 1; --i) v.push_back(i);
    EXPECT_DOUBLE_EQ(quantile_spread(v, 0.5), (61.0 - 40.0) / (2 * 50.5));
    EXPECT_DOUBLE_EQ(quantile_spread(v, 0.1), (17.0 - 4.0) / (2 * 10.9));
    EXPECT_TRUE(std::isinf(quantile_spread(std::vector<double>(10, 0.0), 0.5)));
}

// n frames: `fast` ms for the fastest fifth (every fifth from the first), `slow` for the rest.
std::vector<double> frames(size_t n, double fast, double slow) {
    std::vector<double> v;
    for (size_t i = 0; i < n; ++i) v.push_back(i % 5 ? slow : fast);
    return v;
}

TEST(TimingRule, StopsOnceTheCostIsSettled) {
    TimingRule rule;
    rule.min_frames = 1;
    rule.max_ms = 1e9;
    // Frames whose fastest fifth is steady: the 10th percentile is settled as soon as there is an
    // interval at all, at 53 frames, however the rest of the frames stray.
    EXPECT_FALSE(timing_done(frames(52, 1.0, 9.0), rule));
    EXPECT_TRUE(timing_done(frames(53, 1.0, 9.0), rule));
    // Of these 11 fastest frames, 5 take 1.0 ms and 6 take 1.1, so the interval (ranks 1 and 11) spans
    // 1.0 to 1.1 about the 10th percentile's 1.1: a spread of 4.5%.
    std::vector<double> unsettled = frames(53, 1.0, 9.0);
    for (size_t i = 0; i < unsettled.size(); i += 10) unsettled[i] = 1.1;
    EXPECT_FALSE(timing_done(unsettled, rule));
    rule.spread = 0.05;
    EXPECT_TRUE(timing_done(unsettled, rule));
}

TEST(TimingRule, NeverStopsBeforeTheLeastFrames) {
    TimingRule rule;
    rule.min_frames = 60;
    rule.max_frames = 10;  // the least count wins over every cap
    rule.max_ms = 1;
    EXPECT_FALSE(timing_done(std::vector<double>(59, 1.0), rule));
    EXPECT_TRUE(timing_done(std::vector<double>(60, 1.0), rule));
}

TEST(TimingRule, ACostThatDoesNotSettleStopsAtACap) {
    // Frames of 1.0, 1.1, ... 1.9 ms in turn: the 10th percentile's interval (ranks 4 and 17 of 99 or
    // 100) spans 1.0 to 1.1, a spread of 4.6%, past the 1% asked.
    TimingRule rule;
    rule.min_frames = 5;
    rule.max_ms = 1e9;
    rule.max_frames = 100;
    std::vector<double> v;
    for (int i = 0; i < 100; ++i) v.push_back(1.0 + 0.1 * (i % 10));
    EXPECT_FALSE(timing_done({v.begin(), v.begin() + 99}, rule));
    EXPECT_TRUE(timing_done(v, rule));
    // 30 ms of frames: 15 of 2 ms.
    rule.max_frames = 1000;
    rule.max_ms = 30;
    EXPECT_FALSE(timing_done(std::vector<double>(14, 2.0), rule));
    EXPECT_TRUE(timing_done(std::vector<double>(15, 2.0), rule));
}

} // namespace
} // namespace shadelab
