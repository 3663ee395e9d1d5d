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
    // above the GPU time (1.8 times it here, alone on the machine). The main thread alone, recording
    // and submitting with the validation layer on, is 0.17 times it; 0.5 leaves room for a test
    // running beside this one on the same two cores, which stretches the frame but not its CPU time.
    EXPECT_GT(r.cpu_ms, 0.5 * r.gpu_ms.median);
    // No process keeps more cores busy than the machine has.
    EXPECT_GT(r.cpu_cores, 0.0);
    EXPECT_LE(r.cpu_cores, double(std::thread::hardware_concurrency()) + 0.05);
}

} // namespace
} // namespace shadelab
