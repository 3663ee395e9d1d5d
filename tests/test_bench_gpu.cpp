// `shadelab bench` on the device: the CPU figures it sets beside glmark2's.
#include <thread>

#include <gtest/gtest.h>

#include "bench/bench.h"
#include "gpu/pipelines.h"
#include "gpu_test_env.h"
#include "scene/scene_json.h"

namespace shadelab {
namespace {

using test::GpuTest;

TEST_F(GpuTest, BenchCountsTheCpuTimeOfEveryThread) {
    const BenchScene scene{"pixels", "default-256", 256, 256, [] { return prepare_scene(default_scene()); }, {Shading::Phong}};
    const BenchResult r = run_bench(test::gpu(), scene, scene.make(), Shading::Phong, 2, 30, kColorFormat8);
    ASSERT_GT(r.gpu_ms.median, 0.0);
    // On lavapipe the device is the CPU: between a frame's two timestamps lavapipe's own threads (its
    // queue thread, then its two rasterisers) are running, so the process's CPU time per frame is
    // several times the recording thread's own (6 to 10 times here: the main thread is 0.17 times
    // the GPU time, the process 1.8 times it). A bench that counted only the calling thread would
    // come out equal to it. The ratio of two CPU times does not move when a test beside this one
    // stretches the frame, as a ratio to the GPU time does.
    double main_ms = 0;
    for (const ThreadUse& t : r.threads)
        if (t.main) main_ms = t.run_ms;
    EXPECT_GT(r.cpu_ms, 2.0 * main_ms);
    // No process keeps more cores busy than the machine has.
    EXPECT_GT(r.cpu_cores, 0.0);
    EXPECT_LE(r.cpu_cores, double(std::thread::hardware_concurrency()) + 0.05);

    // Thread by thread (the kernel's schedstat; the calling thread's own CPU clock) the same time adds
    // up as the process total does (getrusage), which bench reads outside the threads' samples: two
    // counts of one thing through two interfaces. Threads below 0.005 ms a frame are left out, so the
    // sum may fall a little short. It can only come out over where a lavapipe thread was still running
    // at a sample, when its schedstat is up to a tick behind. (With the process read inside the
    // samples and the caller's schedstat, it came out 0.7-1.3% over in 25 runs, and once 3% over
    // under ASan; as it is, 0.6-1.4% short in 25 runs, and 1.0-2.9% short in 12 under ASan.)
    double sum = 0;
    bool main_seen = false, rasterised = false;
    for (const ThreadUse& t : r.threads) {
        sum += t.run_ms;
        main_seen = main_seen || t.main;
        rasterised = rasterised || (t.name.rfind("llvmpipe-", 0) == 0 && t.run_ms > 0);
    }
    EXPECT_GT(sum, 0.8 * r.cpu_ms);
    EXPECT_LT(sum, 1.02 * r.cpu_ms + 0.01);
    EXPECT_TRUE(main_seen) << "the recording thread is not among the busy ones";
    EXPECT_TRUE(rasterised) << "no llvmpipe rasteriser thread ran: is this lavapipe?";
}

} // namespace
} // namespace shadelab
