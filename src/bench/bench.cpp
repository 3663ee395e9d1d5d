#include "bench/bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numeric>

#include <sys/resource.h>

#include "mesh/lod.h"
#include "mesh/obj.h"
#include "render/renderer.h"
#include "scene/scene_json.h"
#include "util/error.h"
#include "util/scope.h"
#include "util/split.h"

namespace shadelab {
namespace {

// A UV sphere with segments = 2 * rings has 2 * segments * (rings - 1) triangles.
Scene sphere_scene(double triangles) {
    const int rings = std::max(2, int(std::lround(std::sqrt(triangles / 4.0) + 0.5)));
    Scene s = default_scene();
    s.objects.resize(1);
    s.objects[0].mesh.primitive = Primitive::Sphere;
    s.objects[0].mesh.rings = rings;
    s.objects[0].mesh.segments = 2 * rings;
    return s;
}

// A two-triangle plane facing the camera, far larger than the view: every pixel is shaded once.
Scene fullscreen_scene() {
    Scene s = default_scene();
    s.objects.resize(1);
    Object& o = s.objects[0];
    o.mesh = MeshSpec{};
    o.mesh.primitive = Primitive::Plane;
    o.mesh.subdivisions = 1;
    o.rotate = {90, 0, 0};  // +Y normal to +Z, towards the default camera
    o.scale = {20, 20, 20};
    return s;
}

// User + system time of the whole process so far, in ms.
double process_cpu_ms() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    auto ms = [](const timeval& t) { return double(t.tv_sec) * 1e3 + double(t.tv_usec) * 1e-3; };
    return ms(u.ru_utime) + ms(u.ru_stime);
}

nlohmann::json threads_json(const std::vector<ThreadUse>& threads) {
    nlohmann::json out = nlohmann::json::array();
    for (const ThreadUse& t : threads)
        out.push_back({{"name", t.name}, {"main", t.main}, {"run_ms", t.run_ms}, {"wait_ms", t.wait_ms}});
    return out;
}

} // namespace

Spread spread(const std::vector<double>& v) {
    if (v.empty()) return {};
    const double mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
    return {median(v), mean, *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end())};
}

std::vector<BenchScene> bench_scenes(const BenchPlan& plan) {
    if (plan.groups.empty()) throw InputError("--groups: no group given (" + join(kBenchGroups, ", ") + ")");
    for (const std::string& g : plan.groups)
        if (std::find(kBenchGroups.begin(), kBenchGroups.end(), g) == kBenchGroups.end())
            throw InputError("--groups " + g + ": unknown group (" + join(kBenchGroups, ", ") + ")");
    auto wants = [&](const char* g) { return std::find(plan.groups.begin(), plan.groups.end(), g) != plan.groups.end(); };
    // A group that draws the bunny needs its file, checked before anything is measured.
    auto wants_bunny = [&](const char* g) {
        if (!wants(g)) return false;
        if (!std::filesystem::exists(plan.bunny))
            throw InputError(plan.bunny + ": cannot read file (install glmark2-data, or pass --bunny)");
        return true;
    };

    std::vector<BenchScene> out;
    const std::string bunny = plan.bunny;
    if (wants_bunny("bunny"))
        out.push_back({"bunny", "bunny", 800, 600, [bunny] { return prepare_obj(bunny); }, plan.shadings});
    if (wants_bunny("meshopt-off"))
        out.push_back({"meshopt-off", "bunny", 800, 600, [bunny] { return prepare_obj(bunny, PrepareOptions{false}); }, plan.shadings});
    if (wants_bunny("cull-off"))
        out.push_back({"cull-off", "bunny", 800, 600, [bunny] { return prepare_obj(bunny); }, plan.shadings, false});
    if (wants_bunny("bake-off")) {
        out.push_back({"bake-off", "bunny", 800, 600, [bunny] { return prepare_obj(bunny); }, plan.shadings, true, false});
        out.push_back({"bake-off", "fullscreen-quad", 800, 600, [] { return prepare_scene(fullscreen_scene()); }, plan.shadings,
                       true, false});
    }
    if (wants_bunny("detail")) {
        // One chain for every level, made when the first is drawn; each level keeps the whole bunny's frame.
        struct Levels {
            Scene framed;
            std::shared_ptr<const LodChain> chain;
        };
        const auto levels = std::make_shared<Levels>();
        for (double share : default_detail_shares()) {
            char name[48];
            std::snprintf(name, sizeof name, "bunny-detail-%g", share);
            out.push_back({"detail", name, 800, 600, [bunny, levels, share] {
                               if (!levels->chain) {
                                   levels->framed = prepare_obj(bunny).scene;
                                   levels->chain = std::make_shared<const LodChain>(build_lod_chain(load_obj(bunny)));
                               }
                               Scene scene = levels->framed;
                               scene.objects[0].mesh.detail = share;
                               PrepareOptions options;
                               options.view_height = 600;
                               options.chains = {levels->chain};
                               return prepare_scene(scene, options);
                           },
                           plan.shadings});
        }
    }
    if (wants("triangles"))
        for (double t : {1e3, 3e3, 1e4, 3e4, 1e5, 3e5, 1e6}) {
            if (t > plan.max_triangles * 1.0001) break;
            out.push_back({"triangles", "sphere-" + std::to_string(int64_t(t)), 512, 512,
                           [t] { return prepare_scene(sphere_scene(t)); }, plan.shadings});
        }
    if (wants("pixels"))
        for (uint32_t side = 256; side <= plan.max_side; side *= 2)
            out.push_back({"pixels", "default-" + std::to_string(side), side, side,
                           [] { return prepare_scene(default_scene()); }, plan.shadings});
    if (wants("floor")) {
        Scene empty = default_scene();
        empty.objects.clear();
        out.push_back({"floor", "empty", 800, 600, [empty] { return prepare_scene(empty); }, {Shading::Phong}});
        out.push_back({"floor", "fullscreen-quad", 800, 600, [] { return prepare_scene(fullscreen_scene()); }, plan.shadings});
    }
    return out;
}

BenchResult run_bench(Context& ctx, const BenchScene& scene, PreparedScene prepared, Shading shading, int warmup, int frames,
                      VkFormat color_format) {
    BenchResult r;
    r.group = scene.group;
    r.name = scene.name;
    r.shading = shading;
    r.width = scene.width;
    r.height = scene.height;
    for (const PreparedObject& o : prepared.objects) r.triangles += o.mesh.triangle_count();
    r.warmup = warmup;
    r.frames = frames;

    RenderOptions options;
    options.width = scene.width;
    options.height = scene.height;
    options.shading = shading;
    options.color_format = color_format;
    options.cull_on_cpu = scene.cull_on_cpu;
    options.bake_scene = scene.bake_scene;
    options.mapped_target = false;  // nothing is read back: the frame as the viewer draws it
    const auto t0 = std::chrono::steady_clock::now();
    Renderer renderer = create_renderer(ctx, std::move(prepared), options);
    r.setup_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const AtScopeEnd destroy{[&] { destroy_renderer(renderer); }};
    if (warmup > 0) r.first_frame_ms = render_frames(renderer, warmup).wall_ms.front();
    // The process's CPU time is read outside the threads' samples, so that its stretch holds
    // theirs: thread by thread the frames can add up to less than the process total, never more.
    const double cpu0 = process_cpu_ms();
    const std::vector<ThreadSample> threads0 = sample_threads();
    const auto t1 = std::chrono::steady_clock::now();
    const FrameTimes t = render_frames(renderer, frames, false);
    const double elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    const std::vector<ThreadSample> threads1 = sample_threads();
    const double cpu_ms = process_cpu_ms() - cpu0;
    r.threads = thread_use(threads0, threads1, frames);
    r.cpu_ms = cpu_ms / frames;
    r.cpu_cores = elapsed_ms > 0 ? cpu_ms / elapsed_ms : 0;
    r.wall_ms = spread(t.wall_ms);
    const FrameTimes q = render_frames(renderer, frames, true);
    r.gpu_ms = spread(q.gpu_ms);
    r.wall_with_queries_ms = spread(q.wall_ms);
    r.vertex_invocations = q.vertex_invocations;
    r.fragment_invocations = q.fragment_invocations;
    return r;
}

PipelineCacheProbe probe_pipeline_cache(Context& ctx) {
    PipelineCacheProbe p;
    PipelineLayout layout = create_pipeline_layout(ctx);
    auto create_all = [&](VkPipelineCache cache) {
        const auto t0 = std::chrono::steady_clock::now();
        for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::BlinnPhong}) {
            VkPipeline pipeline = create_pipeline(ctx, layout, PipelineKey{s, 1, SHADELAB_TERM_ALL, false}, {}, cache);
            vkDestroyPipeline(ctx.device, pipeline, nullptr);
        }
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    };
    VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    VkPipelineCache cold = VK_NULL_HANDLE, warm = VK_NULL_HANDLE;
    VK_CHECK(vkCreatePipelineCache(ctx.device, &info, nullptr, &cold));
    p.cold_ms = create_all(cold);
    VK_CHECK(vkGetPipelineCacheData(ctx.device, cold, &p.data_bytes, nullptr));
    std::vector<char> data(p.data_bytes);
    VK_CHECK(vkGetPipelineCacheData(ctx.device, cold, &p.data_bytes, data.data()));
    info.initialDataSize = data.size();
    info.pInitialData = data.data();
    VK_CHECK(vkCreatePipelineCache(ctx.device, &info, nullptr, &warm));
    p.warm_ms = create_all(warm);
    vkDestroyPipelineCache(ctx.device, cold, nullptr);
    vkDestroyPipelineCache(ctx.device, warm, nullptr);
    destroy_pipeline_layout(ctx, layout);
    return p;
}

nlohmann::json to_json(const BenchResult& r) {
    auto s = [](const Spread& x) { return nlohmann::json{{"median", x.median}, {"mean", x.mean}, {"min", x.min}, {"max", x.max}}; };
    return {{"group", r.group},
            {"scene", r.name},
            {"shading", to_string(r.shading)},
            {"width", r.width},
            {"height", r.height},
            {"pixels", uint64_t(r.width) * r.height},
            {"triangles", r.triangles},
            {"warmup", r.warmup},
            {"frames", r.frames},
            {"setup_ms", r.setup_ms},
            {"first_frame_ms", r.first_frame_ms},
            {"wall_ms", s(r.wall_ms)},
            {"gpu_ms", s(r.gpu_ms)},
            {"wall_with_queries_ms", s(r.wall_with_queries_ms)},
            {"cpu_ms", r.cpu_ms},
            {"cpu_cores", r.cpu_cores},
            {"threads", threads_json(r.threads)},
            {"vertex_invocations", r.vertex_invocations},
            {"fragment_invocations", r.fragment_invocations}};
}

std::string format_table(const std::vector<BenchResult>& results) {
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line, "%-12s %-16s %-12s %9s %9s %10s %19s %10s %19s %8s %6s %10s\n", "group", "scene", "shading",
                  "size", "triangles", "wall ms", "wall min-max", "gpu ms", "gpu min-max", "cpu ms", "cores", "vert inv");
    out += line;
    for (const BenchResult& r : results) {
        const std::string size = std::to_string(r.width) + "x" + std::to_string(r.height);
        std::snprintf(line, sizeof line, "%-12s %-16s %-12s %9s %9zu %10.3f %9.3f-%-9.3f %10.3f %9.3f-%-9.3f %8.3f %6.2f %10llu\n",
                      r.group.c_str(), r.name.c_str(), to_string(r.shading), size.c_str(), r.triangles, r.wall_ms.median,
                      r.wall_ms.min, r.wall_ms.max, r.gpu_ms.median, r.gpu_ms.min, r.gpu_ms.max, r.cpu_ms, r.cpu_cores,
                      static_cast<unsigned long long>(r.vertex_invocations));
        out += line;
    }
    return out;
}

std::string format_threads(const std::vector<BenchResult>& results, const std::string& group) {
    std::string out;
    char item[160];
    for (const BenchResult& r : results) {
        if (r.group != group || r.threads.empty()) continue;
        std::snprintf(item, sizeof item, "  %-12s %-16s", to_string(r.shading), r.name.c_str());
        out += item;
        for (const ThreadUse& t : r.threads) {
            std::snprintf(item, sizeof item, "  %s%s %.2f / %.2f", t.name.c_str(), t.main ? " (main)" : "", t.run_ms, t.wait_ms);
            out += item;
        }
        out += "\n";
    }
    return out;
}

} // namespace shadelab
