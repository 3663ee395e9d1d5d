// `shadelab bench`: steady-state frame times of each variant over scenes that sweep triangles and
// pixels, a floor (what lavapipe costs with nothing or one full-screen quad to draw), and the data for
// the table, the JSON file and the charts.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/threads.h"
#include "gpu/context.h"
#include "render/prepare.h"

namespace shadelab {

// Every group `bench` knows, in the order it runs them; by default it runs them all.
inline const std::vector<std::string> kBenchGroups{"bunny", "meshopt-off", "cull-off", "bake-off", "detail", "triangles", "pixels", "floor"};

// One scene at one size; each listed variant is measured on it.
struct BenchScene {
    std::string group;  // one of kBenchGroups
    std::string name;   // "bunny", "bunny-detail-0.25", "sphere-1000", "default-512", "empty", "fullscreen-quad"
    uint32_t width = 512, height = 512;
    std::function<PreparedScene()> make;  // built only when its turn comes, so a 10^6 sphere is not held long
    std::vector<Shading> shadings;
    bool cull_on_cpu = true;  // RenderOptions::cull_on_cpu; off for the "cull-off" group
    bool bake_scene = true;   // RenderOptions::bake_scene; off for the "bake-off" group
};

// A series of frame times. The mean is there to set beside glmark2's FrameTime, which is one too.
struct Spread {
    double median = 0, mean = 0, min = 0, max = 0;
};

struct BenchResult {
    std::string group, name;
    Shading shading = Shading::Phong;
    uint32_t width = 0, height = 0;
    size_t triangles = 0;
    int warmup = 0, frames = 0;
    double setup_ms = 0;        // create_renderer: pipeline, buffers, target
    double first_frame_ms = 0;  // the first warm-up frame, which carries lavapipe's JIT
    // The timed frames carry no queries, as glmark2's carry none; a second series of as many frames
    // with them gives the GPU times and the invocation counts, and its own wall times, which show
    // what the queries cost.
    Spread wall_ms, gpu_ms, wall_with_queries_ms;
    // The process's CPU time (user + system, every thread: lavapipe's queue and rasteriser threads
    // are in it) per timed frame, as glmark2 reports its own with --results cpu; and that time over
    // the timed loop's wall time: how many of the machine's cores the frames kept busy.
    double cpu_ms = 0, cpu_cores = 0;
    std::vector<ThreadUse> threads;  // the same time thread by thread, with each one's wait for a core
    uint64_t vertex_invocations = 0, fragment_invocations = 0;
};

Spread spread(const std::vector<double>& values);

// The standard set: the bunny (optimised and not) at 800x600, the bunny at each level of detail (1 to
// 1/64, mesh/lod.h) at 800x600, framed as the whole bunny, the sphere sweep up to max_triangles at
// 512x512, the default scene at 256^2 up to max_side^2, and the floor at 800x600.
struct BenchPlan {
    std::string bunny = "/usr/share/glmark2/models/bunny.obj";
    std::vector<std::string> groups = kBenchGroups;
    std::vector<Shading> shadings{Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::BlinnPhong};
    double max_triangles = 1e6;
    uint32_t max_side = 2048;
};
// Throws InputError for an unknown group or a missing bunny file (when its group is asked for).
std::vector<BenchScene> bench_scenes(const BenchPlan& plan);

// Renders `warmup` untimed frames, then `frames` timed ones, each submitted alone and waited for,
// into a colour target of `color_format` (kColorFormat8 or kColorFormat); then `frames` more with the
// timestamp and statistics queries.
BenchResult run_bench(Context& ctx, const BenchScene& scene, PreparedScene prepared, Shading shading, int warmup, int frames,
                      VkFormat color_format);

// What a VkPipelineCache holds and saves on this driver: the four variants' pipelines created into an
// empty cache, its data size, then created again from a cache made from that data (times in ms).
struct PipelineCacheProbe {
    size_t data_bytes = 0;
    double cold_ms = 0, warm_ms = 0;
};
PipelineCacheProbe probe_pipeline_cache(Context& ctx);

nlohmann::json to_json(const BenchResult& r);
// A fixed-width table, one row per result.
std::string format_table(const std::vector<BenchResult>& results);
// One line per result of `group`: each busy thread's time on a CPU and runnable wait, per frame.
std::string format_threads(const std::vector<BenchResult>& results, const std::string& group);

} // namespace shadelab
