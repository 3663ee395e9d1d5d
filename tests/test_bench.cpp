// The summary of a series of frame times that `shadelab bench` reports, and what it reads from glmark2.
#include <algorithm>

#include <gtest/gtest.h>

#include "bench/bench.h"
#include "bench/glmark2.h"
#include "bench/threads.h"

#include <unistd.h>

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

TEST(Threads, UseIsPerFrameBusiestFirstAndSkipsNewAndIdleThreads) {
    const int self = int(getpid());
    const std::vector<ThreadSample> before{{self, "shadelab", 100, 10}, {7, "llvmpipe-0", 50, 5}, {8, "llvmpipe-1", 60, 6}};
    const std::vector<ThreadSample> after{{self, "shadelab", 110, 12},      // 10 ms run, 2 waiting over 10 frames
                                          {7, "llvmpipe-0", 90, 25},        // 40, 20
                                          {8, "llvmpipe-1", 60.01, 6},      // 0.001 ms a frame: idle
                                          {9, "shadela:disk$0", 500, 0}};   // not in `before`
    const std::vector<ThreadUse> u = thread_use(before, after, 10);
    ASSERT_EQ(u.size(), 2u);
    EXPECT_EQ(u[0].name, "llvmpipe-0");
    EXPECT_DOUBLE_EQ(u[0].run_ms, 4.0);
    EXPECT_DOUBLE_EQ(u[0].wait_ms, 2.0);
    EXPECT_FALSE(u[0].main);
    EXPECT_EQ(u[1].tid, self);
    EXPECT_TRUE(u[1].main);
    EXPECT_DOUBLE_EQ(u[1].run_ms, 1.0);
    EXPECT_DOUBLE_EQ(u[1].wait_ms, 0.2);
    EXPECT_TRUE(thread_use(before, after, 0).empty());
}

TEST(Threads, SampleSeesThisThreadRunning) {
    const std::vector<ThreadSample> a = sample_threads();
    volatile double x = 0;
    for (int i = 0; i < 20000000; ++i) x = x + 1e-9 * i;  // about 20 ms of work on this thread
    const std::vector<ThreadSample> b = sample_threads();
    const int self = int(getpid());  // the test runs on the main thread
    const std::vector<ThreadUse> u = thread_use(a, b, 1);
    const auto me = std::find_if(u.begin(), u.end(), [&](const ThreadUse& t) { return t.tid == self; });
    ASSERT_NE(me, u.end());
    EXPECT_GT(me->run_ms, 1.0);
}

// Lines as glmark2 2023.01 prints them on this machine, with and without --results fps:cpu.
TEST(Glmark2Output, ReadsFrameTimeAndCpuPerFrame) {
    const std::string text =
        "=======================================================\n"
        "[shading] duration=2:model=bunny:shading=gouraud: FPS: 93 FrameTime: 10.836 ms (User: 14.480 ms, System: 0.370 ms) CpuBusy: 69%\n"
        "=======================================================\n"
        "                                  glmark2 Score: 92 \n";
    const Glmark2Result r = parse_glmark2_output(text, "gouraud");
    EXPECT_TRUE(r.error.empty());
    EXPECT_EQ(r.shading, "gouraud");
    EXPECT_DOUBLE_EQ(r.fps, 93.0);
    EXPECT_DOUBLE_EQ(r.frame_ms, 10.836);
    EXPECT_NEAR(r.cpu_ms, 14.850, 1e-9);  // user + system
    EXPECT_NE(r.line.find("CpuBusy: 69%"), std::string::npos);
}

TEST(Glmark2Output, WithoutCpuFiguresTheFrameTimeStillCounts) {
    const Glmark2Result r =
        parse_glmark2_output("[shading] duration=5:model=bunny:shading=phong: FPS: 91 FrameTime: 11.103 ms\n", "phong");
    EXPECT_TRUE(r.error.empty());
    EXPECT_DOUBLE_EQ(r.frame_ms, 11.103);
    EXPECT_EQ(r.cpu_ms, 0.0);
}

TEST(Glmark2Output, NoResultLineIsAnError) {
    const Glmark2Result r = parse_glmark2_output("Error: main: Could not initialize canvas\n", "phong");
    EXPECT_FALSE(r.error.empty());
    EXPECT_EQ(r.frame_ms, 0.0);
}

} // namespace
} // namespace shadelab
