#include "app/bench_command.h"

#include <algorithm>
#include <csignal>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include <sys/utsname.h>

#include "bench/bench.h"
#include "bench/glmark2.h"
#include "gpu/pipelines.h"
#include "render/renderer.h"  // median
#include "util/error.h"
#include "util/files.h"
#include "util/interrupt.h"
#include "util/output_folder.h"
#include "util/scope.h"
#include "util/split.h"
#include "util/tool_script.h"

namespace shadelab {

void add_bench_command(CLI::App& app, BenchArgs& a) {
    CLI::App* cmd = app.add_subcommand("bench", "Steady-state frame times per variant: bunny, triangle and pixel sweeps, floor, glmark2");
    cmd->add_option("--frames", a.frames, "Timed frames per variant and scene, after the warm-up")->check(CLI::Range(1, 100000))->capture_default_str();
    cmd->add_option("--warmup", a.warmup, "Untimed frames first (the first carries the JIT)")->check(CLI::Range(0, 100000))->capture_default_str();
    a.groups = join(kBenchGroups, ",");
    cmd->add_option("--groups", a.groups, "Comma-separated: " + join(kBenchGroups, ", "))->capture_default_str();
    cmd->add_option("--shading", a.shading, "Comma-separated variants")->capture_default_str();
    cmd->add_option("--target", a.target, "Colour target: unorm8 (a display frame, like glmark2's RGBA8) or float (render's and compare's)")
        ->check(CLI::IsMember({"unorm8", "float"}))->capture_default_str();
    cmd->add_option("--bunny", a.bunny, "The bunny OBJ (Debian's glmark2-data)")->capture_default_str();
    cmd->add_option("--max-triangles", a.max_triangles, "Largest sphere of the triangle sweep (1e3 .. 1e6)")->check(CLI::Range(1e3, 1e6))->capture_default_str();
    cmd->add_option("--max-size", a.max_size, "Largest side of the pixel sweep (256 .. 2048, doubling)")->check(CLI::Range(256, 2048))->capture_default_str();
    cmd->add_flag("--glmark2", a.glmark2, "Also run glmark2's shading scene on the same bunny and size, under a private Xvfb");
    cmd->add_option("--glmark2-duration", a.glmark2_duration, "Seconds per glmark2 run")->check(CLI::Range(1.0, 600.0))->capture_default_str();
    cmd->add_option("--glmark2-rounds", a.glmark2_rounds, "Rounds of each bunny variant alternating with its glmark2 shading; the ratio is their median")
        ->check(CLI::Range(1, 20))->capture_default_str();
    cmd->add_option("--out", a.out, "Output folder (bench.json, table.txt, charts)")->capture_default_str();
    cmd->add_flag("--no-charts", a.no_charts, "Skip the charts");
    cmd->add_option("--device", a.device, "Vulkan device: an index or part of its name");
}

namespace {

const char* glmark2_name(Shading s) {
    switch (s) {
    case Shading::Gouraud: return "gouraud";
    case Shading::Phong: return "phong";
    case Shading::BlinnPhong: return "blinn-phong-inf";
    default: return "gouraud";  // glmark2 has no flat shading: compared with its cheapest
    }
}

nlohmann::json machine(const Context& ctx) {
    utsname u{};
    uname(&u);
    const char* threads = std::getenv("LP_NUM_THREADS");
    char when[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return {{"device", ctx.properties.deviceName},
            {"driver_version", ctx.properties.driverVersion},
            {"hardware_concurrency", std::thread::hardware_concurrency()},
            {"LP_NUM_THREADS", threads ? nlohmann::json(threads) : nlohmann::json(nullptr)},
            {"kernel", std::string(u.sysname) + " " + u.release + " " + u.machine},
            {"date", when}};
}

// One round of a bunny variant and its glmark2 shading, run one right after the other.
struct Paired {
    Shading shading;
    int round = 0;
    Spread shadelab;
    double shadelab_cpu_ms = 0;  // CPU time per frame, as glmark2's (--results cpu)
    Glmark2Result glmark2;
};

const BenchResult* find(const std::vector<BenchResult>& rs, const std::string& group, const std::string& name, Shading s) {
    for (const BenchResult& r : rs)
        if (r.group == group && r.name == name && r.shading == s) return &r;
    return nullptr;
}

void draw_bench_charts(const std::filesystem::path& out) {
    const std::filesystem::path script = find_tool_script("bench_chart.py", "SHADELAB_BENCH_CHART");
    if (script.empty()) return;
    const int status = run_tool_script(script, {out / "bench.json", out});
    // Exit 4: a file it could not write, which it has named: the run fails, as for any file it writes.
    if (status == 4) throw EnvironmentError(out.string() + ": " + script.string() + " could not write its charts");
    if (status != 0) std::fprintf(stderr, "shadelab: charts: %s exited with status %d\n", script.c_str(), status);
}

// What a bench run writes into its folder, and nothing else: a re-run replaces the folder whole.
const std::vector<std::string> kBenchFiles = {"table.txt", "bench.json", "bench.png", "bench.svg", "slopes.json"};

int run_bench_into(const BenchArgs& a, const BenchPlan& plan, const std::vector<BenchScene>& scenes, const std::filesystem::path& out);

} // namespace

int run_bench_command(const BenchArgs& a) {
    BenchPlan plan;
    plan.bunny = a.bunny;
    // A list that names an item twice would measure it twice and report both, as compare refuses it.
    plan.groups.clear();
    for (const std::string& group : split_commas(a.groups)) {
        if (std::find(plan.groups.begin(), plan.groups.end(), group) != plan.groups.end()) throw InputError("--groups " + group + ": named twice");
        plan.groups.push_back(group);
    }
    plan.max_triangles = a.max_triangles;
    plan.max_side = uint32_t(a.max_size);
    plan.shadings.clear();
    for (const std::string& name : split_commas(a.shading)) {
        Shading s;
        if (!parse_shading(name, s)) throw InputError("--shading " + name + ": unknown shading (flat, gouraud, phong, blinn-phong)");
        if (std::find(plan.shadings.begin(), plan.shadings.end(), s) != plan.shadings.end()) throw InputError("--shading " + name + ": named twice");
        plan.shadings.push_back(s);
    }
    if (plan.shadings.empty()) throw InputError("--shading: no variant given");
    const std::vector<BenchScene> scenes = bench_scenes(plan);
    // The run is written beside --out and swapped in once it is whole (util/output_folder.h). It stops
    // at its next run of a variant on Ctrl-C or SIGTERM, and writes what it has measured.
    stop_on_interrupt();
    return run_in_output_folder(a.out, kBenchFiles, [&](const std::filesystem::path& out) { return run_bench_into(a, plan, scenes, out); });
}

namespace {

// The measurements, written into `out` (the staging folder).
int run_bench_into(const BenchArgs& a, const BenchPlan& plan, const std::vector<BenchScene>& scenes, const std::filesystem::path& out) {
    // SHADELAB_VALIDATION=1 (as in the tests) adds the validation layer; it slows every frame, so the
    // figures of such a run are not the ones to quote.
    const char* v = std::getenv("SHADELAB_VALIDATION");
    const bool validation = v && std::string(v) != "0" && std::string(v) != "";
    const VkFormat color_format = a.target == "float" ? kColorFormat : kColorFormat8;
    std::vector<BenchResult> results;
    std::vector<Paired> paired;
    nlohmann::json info;
    PipelineCacheProbe cache;
    size_t total = 0, done = 0;  // runs of a variant on a scene, each glmark2 round counted
    for (const BenchScene& scene : scenes) total += scene.shadings.size() * size_t(scene.group == "bunny" && a.glmark2 ? a.glmark2_rounds : 1);
    {
        Context ctx = create_context({a.device, validation, {}, {}});
        const AtScopeEnd close{[&] { destroy_context(ctx); }};
        info = machine(ctx);
        cache = probe_pipeline_cache(ctx);
        std::optional<Glmark2Display> display;  // started at the first bunny, for every glmark2 run
        for (const BenchScene& scene : scenes) {
            if (interrupt_signal()) break;  // Ctrl-C or SIGTERM: stop here, and write what is measured
            PreparedScene prepared = scene.make();
            // Side by side with glmark2: the machine's speed drifts by more than the difference being
            // measured, so each bunny variant alternates with its glmark2 shading, round after round,
            // and the ratio quoted is the median of the rounds'. The table keeps the first round.
            const bool beside = scene.group == "bunny" && a.glmark2;
            if (beside && !display) display.emplace();
            for (int round = 1; round <= (beside ? a.glmark2_rounds : 1) && !interrupt_signal(); ++round) {
                for (Shading s : scene.shadings) {
                    if (interrupt_signal()) break;
                    BenchResult r = run_bench(ctx, scene, prepared, s, a.warmup, a.frames, color_format);
                    std::fprintf(stderr, "  %-12s %-16s %-12s %8.3f ms\n", r.group.c_str(), r.name.c_str(), to_string(s), r.wall_ms.median);
                    if (beside) {
                        Glmark2Result g = run_glmark2(*display, glmark2_name(s), "bunny", scene.width, scene.height, a.glmark2_duration);
                        std::fprintf(stderr, "  %-12s %-16s %-12s %8.3f ms (glmark2 %s, round %d)\n", "", "", "", g.frame_ms,
                                     g.shading.c_str(), round);
                        paired.push_back({s, round, r.wall_ms, r.cpu_ms, std::move(g)});
                    }
                    if (round == 1) results.push_back(std::move(r));
                    ++done;
                }
            }
        }
    }

    nlohmann::json j;
    j["machine"] = info;
    j["validation"] = validation;
    j["pipeline_cache"] = {{"data_bytes", cache.data_bytes}, {"create_4_pipelines_cold_ms", cache.cold_ms},
                           {"create_4_pipelines_from_cache_ms", cache.warm_ms}};
    j["target"] = a.target;
    j["frames"] = a.frames;
    j["warmup"] = a.warmup;
    j["complete"] = done == total;
    j["done"] = done;
    j["runs"] = total;
    j["results"] = nlohmann::json::array();
    for (const BenchResult& r : results) j["results"].push_back(to_json(r));

    std::string summary;
    char line[256];
    // Ratios against glmark2 on the bunny. glmark2's FrameTime is a mean (its run's time over its
    // frames), so the like-for-like ratio is shadelab's mean; the median's, which outliers move less,
    // is beside it.
    j["glmark2"] = nlohmann::json::array();
    for (const Paired& p : paired)
        j["glmark2"].push_back({{"shading", p.glmark2.shading}, {"beside", to_string(p.shading)}, {"round", p.round},
                                {"fps", p.glmark2.fps}, {"frame_ms", p.glmark2.frame_ms}, {"cpu_ms", p.glmark2.cpu_ms},
                                {"line", p.glmark2.line},
                                {"error", p.glmark2.error}});
    j["ratios"] = nlohmann::json::array();
    if (!paired.empty())
        summary += "\nshadelab / glmark2 on the bunny at 800x600, rounds alternating (glmark2's FrameTime is a mean over its run;\n"
                   "CPU per frame: each process's user + system time, all threads, over its frames, shadelab / glmark2):\n";
    for (Shading s : plan.shadings) {
        nlohmann::json rounds = nlohmann::json::array();
        std::vector<double> by_median, by_mean, by_cpu;
        for (const Paired& p : paired) {
            if (p.shading != s || p.glmark2.frame_ms <= 0) continue;
            by_median.push_back(p.shadelab.median / p.glmark2.frame_ms);
            by_mean.push_back(p.shadelab.mean / p.glmark2.frame_ms);
            const double cpu_ratio = p.glmark2.cpu_ms > 0 ? p.shadelab_cpu_ms / p.glmark2.cpu_ms : 0;
            if (cpu_ratio > 0) by_cpu.push_back(cpu_ratio);
            rounds.push_back({{"round", p.round}, {"shadelab_ms", p.shadelab.median}, {"shadelab_mean_ms", p.shadelab.mean},
                              {"glmark2_ms", p.glmark2.frame_ms}, {"ratio", by_median.back()}, {"ratio_mean", by_mean.back()},
                              {"shadelab_cpu_ms", p.shadelab_cpu_ms}, {"glmark2_cpu_ms", p.glmark2.cpu_ms}, {"cpu_ratio", cpu_ratio}});
            std::snprintf(line, sizeof line,
                          "  %-12s round %d: median %8.3f ms, mean %8.3f ms   glmark2 %-16s %8.3f ms   ratio: median %.3f, mean %.3f"
                          "   CPU per frame %.2f / %.2f ms\n",
                          to_string(s), p.round, p.shadelab.median, p.shadelab.mean, p.glmark2.shading.c_str(), p.glmark2.frame_ms,
                          by_median.back(), by_mean.back(), p.shadelab_cpu_ms, p.glmark2.cpu_ms);
            summary += line;
        }
        if (by_median.empty()) continue;
        j["ratios"].push_back({{"shading", to_string(s)}, {"glmark2", glmark2_name(s)}, {"rounds", rounds},
                               {"ratio", median(by_median)}, {"ratio_mean", median(by_mean)}, {"cpu_ratio", median(by_cpu)}});
        std::snprintf(line, sizeof line, "  %-12s median of %zu rounds: ratio by median %.3f, by mean %.3f, by CPU per frame %.3f\n",
                      to_string(s), by_median.size(), median(by_median), median(by_mean), median(by_cpu));
        summary += line;
    }
    // Distance from the floor: the same size with nothing drawn, and one full-screen quad.
    j["floor"] = nlohmann::json::array();
    const BenchResult* empty = find(results, "floor", "empty", Shading::Phong);
    for (Shading s : plan.shadings) {
        const BenchResult* r = find(results, "bunny", "bunny", s);
        const BenchResult* quad = find(results, "floor", "fullscreen-quad", s);
        if (!r || !empty || !quad) continue;
        if (summary.find("floor") == std::string::npos)
            summary += "\nbunny against the floor at 800x600 (wall medians):\n";
        j["floor"].push_back({{"shading", to_string(s)}, {"bunny_ms", r->wall_ms.median}, {"empty_ms", empty->wall_ms.median},
                              {"fullscreen_quad_ms", quad->wall_ms.median}, {"over_empty", r->wall_ms.median / empty->wall_ms.median},
                              {"over_fullscreen_quad", r->wall_ms.median / quad->wall_ms.median}});
        std::snprintf(line, sizeof line, "  %-12s bunny %8.3f ms   empty %8.3f ms   full-screen quad %8.3f ms   bunny/quad %.2f\n",
                      to_string(s), r->wall_ms.median, empty->wall_ms.median, quad->wall_ms.median, r->wall_ms.median / quad->wall_ms.median);
        summary += line;
    }

    if (const std::string threads = format_threads(results, "bunny"); !threads.empty())
        summary += "\nthe bunny's frames thread by thread, ms per frame on a CPU / runnable but waiting for one:\n" + threads;

    std::snprintf(line, sizeof line, "\nVkPipelineCache: %zu bytes after the 4 variants; creating them %.2f ms into an empty cache, %.2f ms from its data\n",
                  cache.data_bytes, cache.cold_ms, cache.warm_ms);
    summary += line;
    const std::string table = format_table(results) + summary;
    std::printf("%s", table.c_str());
    write_file(out / "table.txt", table);
    write_file(out / "bench.json", j.dump(2) + "\n");
    std::fflush(stdout);  // the chart script writes to the same stdout
    if (!a.no_charts) draw_bench_charts(out);
    if (const int signal = interrupt_signal(); signal && done < total) {
        std::fprintf(stderr, "shadelab: interrupted by %s after %zu of %zu runs: %s holds those, marked \"complete\": false\n",
                     signal == SIGINT ? "SIGINT" : "SIGTERM", done, total, a.out.c_str());
        return interrupted_exit_code(signal);
    }
    if (int n = validation_message_count(); n > 0) {
        std::fprintf(stderr, "shadelab: %d validation messages\n", n);
        return 3;
    }
    return 0;
}

} // namespace

} // namespace shadelab
