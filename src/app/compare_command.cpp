#include "app/compare_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include <unistd.h>

#include "compare/results.h"
#include "gpu/glsl_child.h"
#include "gpu/metrics_pass.h"
#include "gpu/pipeline_store.h"
#include "mesh/lod.h"
#include "util/error.h"
#include "util/files.h"
#include "util/interrupt.h"
#include "util/output_folder.h"
#include "util/scope.h"
#include "util/size.h"
#include "util/split.h"
#include "util/tool_script.h"

namespace shadelab {

void add_compare_command(CLI::App& app, CompareArgs& a) {
    CLI::App* cmd = app.add_subcommand("compare", "Sweep shading variants and levels (tessellations, levels of detail) against a reference");
    cmd->add_option("scenes", a.scenes, "Scene files (.json) or meshes (.obj); default: the built-in set");
    cmd->add_option("--shading", a.shading, "Comma-separated variants")->capture_default_str();
    cmd->add_option("--tessellations", a.tessellations, "Comma-separated levels for primitives (default 8,16,32,64,128,256)");
    cmd->add_option("--details", a.details, "Comma-separated shares of the authored triangles for meshes from files (default 1,1/2,...,1/64)");
    cmd->add_option("--size", a.size, "Image size WxH")->capture_default_str();
    cmd->add_option("--frames", a.frames, "Least timed frames per configuration, after one warm-up")->check(CLI::Range(1, 10000))->capture_default_str();
    cmd->add_option("--out", a.out, "Output folder")->capture_default_str();
    cmd->add_option("--target-error", a.target_error, "RMSE target (linear) for the recommendation")->capture_default_str();
    cmd->add_option("--sweep-light", a.sweep_light, "Light-arc steps for the stability sweep (0: none)")->check(CLI::Range(0, 100000))->capture_default_str();
    cmd->add_option("--variant", a.variants, "A user GLSL fragment shader to add to the sweep (repeatable)");
    cmd->add_option("--shard", a.shard, "i/n: run every n-th configuration, starting at i (0-based)");
    cmd->add_option("--merge", a.merge, "Join the results of these shard folders into --out")->expected(1, -1);
    cmd->add_option("--metrics", a.metrics, "Where the errors, heat maps and highlights are computed: gpu (a compute pass) or cpu")
        ->capture_default_str();
    cmd->add_flag("--quiet", a.quiet, "No progress (a bar on a terminal, a line per scene elsewhere)");
    cmd->add_flag("--no-charts", a.no_charts, "Skip the charts and the HTML report");
    cmd->add_option("--device", a.device, "Vulkan device: an index or part of its name");
}

namespace {

std::vector<Variant> parse_variants(const CompareArgs& a) {
    std::vector<Variant> out;
    // Rows, images and the recommendation are keyed by the variant's name, so two of one name would
    // overwrite each other's results: each name is checked as it comes, before anything is compiled.
    const auto claim = [&](const std::string& name) {
        if (std::any_of(out.begin(), out.end(), [&](const Variant& v) { return v.name == name; }))
            throw InputError("--shading/--variant " + name + ": named twice (a --variant takes its file's name)");
    };
    for (const std::string& name : split_commas(a.shading)) {
        Variant v;
        if (!parse_shading(name, v.shading)) throw InputError("--shading " + name + ": unknown shading (flat, gouraud, phong, blinn-phong)");
        claim(name);
        v.name = name;
        out.push_back(v);
    }
    for (const std::string& file : a.variants) {
        std::ifstream in(file);
        if (!in) throw InputError(file + ": cannot read file");
        std::stringstream text;
        text << in.rdbuf();
        const std::filesystem::path dir = std::filesystem::path(file).parent_path();
        Variant v;
        v.name = std::filesystem::path(file).stem().string();
        claim(v.name);
        v.shading = Shading::Phong;  // phong.vert's inputs: world position, unit normal, object index
        for (bool ids : {false, true}) {
            // In a child process bounded in memory and time: a #define that doubles at each level
            // is one line past the bound, not the machine's memory (gpu/glsl_child.h).
            GlslResult r = compile_glsl_bounded(text.str(), file, VK_SHADER_STAGE_FRAGMENT_BIT, {dir.empty() ? "." : dir},
                                                ids ? std::vector<std::string>{"WRITE_ID"} : std::vector<std::string>{});
            if (!r.ok()) {
                // One line, as every input error is: glslang's "FILE:LINE: message" lines joined.
                std::string line, part;
                std::istringstream lines(r.error);
                while (std::getline(lines, part))
                    if (part.find("compilation errors") == std::string::npos) line += (line.empty() ? "" : "; ") + part;
                throw InputError(line);
            }
            (ids ? v.frag_ids : v.frag) = std::move(r.spirv);
        }
        out.push_back(v);
    }
    if (out.empty()) throw InputError("--shading: no variants to sweep");
    return out;
}

std::vector<int> parse_levels(const std::string& text) {
    if (text.empty()) return geometric_levels(8, 256, 6);
    std::vector<int> out;
    for (const std::string& item : split_commas(text)) {
        char* end = nullptr;
        const long v = std::strtol(item.c_str(), &end, 10);
        if (*end != 0 || v < 3 || v > 4096) throw InputError("--tessellations " + item + ": expected integers from 3 to 4096");
        if (std::find(out.begin(), out.end(), int(v)) != out.end()) throw InputError("--tessellations " + item + ": named twice");
        out.push_back(int(v));
    }
    if (out.empty()) throw InputError("--tessellations " + text + ": no level given");
    return out;
}

// Shares such as "1/4" or "0.25", each in (0, 1].
std::vector<double> parse_details(const std::string& text) {
    if (text.empty()) return default_detail_shares();
    std::vector<double> out;
    for (const std::string& item : split_commas(text)) {
        double v = 0;
        char* end = nullptr;
        const size_t slash = item.find('/');
        std::string num, den;  // declared here: `end` points into them until the check below
        if (slash == std::string::npos) {
            v = std::strtod(item.c_str(), &end);
        } else {
            num = item.substr(0, slash);
            den = item.substr(slash + 1);
            const long n = std::strtol(num.c_str(), &end, 10);
            if (*end == 0 && !num.empty()) {
                const long d = std::strtol(den.c_str(), &end, 10);
                v = !den.empty() && d > 0 ? double(n) / double(d) : 0;
            }
        }
        if (!end || *end != 0 || item.empty() || !(v > 0 && v <= 1))
            throw InputError("--details " + item + ": expected shares of the authored triangles in (0, 1], such as 1/4 or 0.25");
        if (std::find(out.begin(), out.end(), v) != out.end()) throw InputError("--details " + item + ": named twice");
        out.push_back(v);
    }
    if (out.empty()) throw InputError("--details " + text + ": no level given");
    return out;
}

void parse_shard(const std::string& text, int& index, int& count) {
    index = 0, count = 1;
    if (text.empty()) return;
    if (std::sscanf(text.c_str(), "%d/%d", &index, &count) != 2 || count < 1 || index < 0 || index >= count)
        throw InputError("--shard " + text + ": expected i/n with 0 <= i < n");
}

// Progress on stderr, unless --quiet. On a terminal, one bar redrawn in place with '\r'. Anywhere else (a
// pipe, a file, a CI log), where each redraw would only lengthen one line, a line for each group of
// configurations (a scene, the light arc) as its last one finishes.
struct Progress {
    bool quiet = false;
    size_t total = 0;
    bool terminal = isatty(STDERR_FILENO) == 1;
    std::string group;                 // the group under way
    std::chrono::steady_clock::time_point began;  // when it began
};

// Called before each configuration, `done` of the total finished, with the group it belongs to and
// its label; and once at the end, with an empty group and "done".
void progress(Progress& p, size_t done, const std::string& group, const std::string& label) {
    if (p.quiet) return;
    if (p.terminal) {
        const int width = 30;
        const int filled = p.total ? int(width * done / p.total) : width;
        std::fprintf(stderr, "\r[%s%s] %zu/%zu %-40s", std::string(size_t(filled), '#').c_str(),
                     std::string(size_t(width - filled), '.').c_str(), done, p.total, label.c_str());
        if (done == p.total) std::fprintf(stderr, "\n");
    } else if (group != p.group) {
        const auto now = std::chrono::steady_clock::now();
        if (!p.group.empty())
            std::fprintf(stderr, "shadelab: [%zu/%zu] %s done in %.1f s\n", done, p.total, p.group.c_str(),
                         std::chrono::duration<double>(now - p.began).count());
        p.group = group;
        p.began = now;
    }
    std::fflush(stderr);
}

// Draws the charts and the report with Debian's matplotlib; a missing Python or matplotlib is one line.
void draw_compare_charts(const std::filesystem::path& out) {
    const std::filesystem::path script = find_tool_script("charts.py", "SHADELAB_CHARTS");
    if (script.empty()) return;
    // Exit 3: no matplotlib, which the script has said in its one line; the report is written without charts.
    // Exit 4: a file it could not write, which it has named: the run fails, as for any file it writes.
    const int status = run_tool_script(script, {out});
    if (status == 4) throw EnvironmentError(out.string() + ": " + script.string() + " could not write its charts and report");
    if (status != 0 && status != 3) std::fprintf(stderr, "shadelab: charts failed: %s exited with status %d\n", script.c_str(), status);
}

void write_outputs(const std::filesystem::path& out, const nlohmann::json& doc, const std::vector<Row>& rows, bool charts) {
    write_csv(out / "results.csv", rows);
    write_file(out / "results.json", doc.dump(1) + "\n");
    if (charts) draw_compare_charts(out);
}


void print_recommendation(const std::vector<Row>& rows, double target) {
    std::printf("cheapest configuration with RMSE <= %g:\n", target);
    for (const Recommendation& r : recommend(rows, target)) {
        if (r.row) {
            std::printf("  %-16s %s at %s (RMSE %.5f, %.3f ms/frame, %.3f at the 10th percentile, %llu triangles)\n", r.scene.c_str(),
                        r.row->shading.c_str(), level_text(*r.row).c_str(), r.row->error.rmse, r.row->wall_ms, r.row->wall_ms_p10,
                        (unsigned long long)r.row->triangles);
            std::printf("  %-16s %s\n", "", r.reason.c_str());
        } else {
            std::printf("  %-16s none of the swept configurations meets the target\n", r.scene.c_str());
        }
    }
    // For meshes from files, the level of detail each variant needs: the question their axis answers.
    bool header = false;
    for (const VariantRecommendation& r : recommend_per_variant(rows, target)) {
        if (!std::any_of(rows.begin(), rows.end(), [&](const Row& x) { return x.scene == r.scene && x.detail != 0; })) continue;
        if (!header) std::printf("cheapest level of each variant with RMSE <= %g, for meshes from files:\n", target);
        header = true;
        if (r.row)
            std::printf("  %-16s %-12s detail %s (%llu triangles, RMSE %.5f, %.3f ms/frame)\n", r.scene.c_str(), r.shading.c_str(),
                        share_text(r.row->detail).c_str(), (unsigned long long)r.row->triangles, r.row->error.rmse, r.row->wall_ms);
        else
            std::printf("  %-16s %-12s no swept level meets the target\n", r.scene.c_str(), r.shading.c_str());
    }
}

std::string image_name(const std::string& scene, const std::string& what) { return "images/" + scene + "-" + what + ".png"; }

// A level in image names and the progress line: "t16" for primitives, "d0.25" for meshes from files
// (the share as a number, which a file name can hold), "t16-d0.25" for both.
std::string level_stem(const SweepScene& scene, const Level& level) {
    std::string out = has_primitives(scene) ? "t" + std::to_string(level.tessellation) : "";
    if (has_files(scene)) {
        char share[32];
        std::snprintf(share, sizeof share, "d%.9g", level.detail);
        out += (out.empty() ? "" : "-") + std::string(share);
    }
    return out;
}

// The step the light arc runs at: coarse, but not so coarse that no variant has a highlight left. The
// first tessellation >= 16, or in a scene of meshes from files only the first detail >= 1/16; else the
// finest step. `levels` run from coarse to fine.
Level arc_level(const SweepScene& scene, const std::vector<Level>& levels) {
    for (const Level& l : levels)
        if (has_primitives(scene) ? l.tessellation >= 16 : l.detail >= 1.0 / 16) return l;
    return levels.back();
}

// The shard a results.json came from, "i/n": false for a file without one (a merged one says "merged
// from N"; a hand-made one may say nothing).
bool shard_of(const nlohmann::json& doc, int& index, int& count) {
    if (!doc.contains("shard") || !doc["shard"].is_string()) return false;
    try {
        parse_shard(doc["shard"].get<std::string>(), index, count);
    } catch (const InputError&) {
        return false;
    }
    return true;
}

// What a compare run writes into its folder, and nothing else: a re-run replaces the folder whole.
const std::vector<std::string> kCompareFiles = {"results.csv", "results.json", "report.html", "error_vs_time.png",
                                                "error_vs_time.svg", "error_vs_triangles.png", "error_vs_triangles.svg",
                                                "stability.png", "stability.svg", "images", "scenes"};

int run_merge(const CompareArgs& a, const std::filesystem::path& out) {
    // A merge joins finished shards; what would choose a sweep has no say in it, so it is refused
    // rather than ignored.
    const CompareArgs defaults;
    if (!a.scenes.empty() || !a.shard.empty() || !a.variants.empty() || a.shading != defaults.shading ||
        a.tessellations != defaults.tessellations || a.details != defaults.details || a.size != defaults.size || a.frames != defaults.frames ||
        a.sweep_light != defaults.sweep_light || !a.device.empty() || a.metrics != defaults.metrics)
        throw InputError("--merge joins the shards' results as they are: scenes, --shard, --shading, --variant, --tessellations, "
                         "--details, --size, --frames, --sweep-light, --metrics and --device belong to the runs that made them");
    make_folder(out / "images");
    std::vector<Row> rows;
    nlohmann::json doc, all_rows = nlohmann::json::array();
    // Which file each configuration came from: a shard named twice, or shards of two different
    // sweeps, would otherwise be joined into one report without a word.
    std::map<std::tuple<std::string, std::string, int, double>, std::string> source;
    std::string first_file;
    struct Shard { int index, count; std::string file; };
    std::vector<Shard> shards;
    bool every_shard_known = true;
    for (const std::string& dir : a.merge) {
        const std::filesystem::path file = std::filesystem::path(dir) / "results.json";
        std::ifstream in(file);
        if (!in) throw InputError(file.string() + ": cannot read file");
        nlohmann::json shard;
        try {
            shard = nlohmann::json::parse(in);
        } catch (const nlohmann::json::exception& e) {
            throw InputError(file.string() + ": " + e.what());
        }
        // Only the keys read below are checked; the rows themselves by row_from_json.
        const auto is = [&](const char* key, bool (nlohmann::json::*kind)() const noexcept) {
            return !shard.contains(key) || (shard[key].*kind)();
        };
        if (!shard.is_object() || !shard.contains("rows") || !shard["rows"].is_array() || !is("references", &nlohmann::json::is_object) ||
            !is("stability", &nlohmann::json::is_array))
            throw InputError(file.string() + ": not the results.json of shadelab compare (an object with an array of rows)");
        // An interrupted shard holds part of its configurations: merged, the rest would be missing
        // from the report without a word, as a missing shard's would.
        if (shard.value("complete", true) == false)
            throw InputError(file.string() + ": an incomplete shard (interrupted after " + shard.value("done", nlohmann::json()).dump() + " of " +
                             shard.value("configurations", nlohmann::json()).dump() + " configurations): run it again, then merge");
        if (doc.is_null()) {
            doc = shard;
            first_file = file.string();
        }
        for (const char* key : {"width", "height", "tessellations", "details", "scenes", "variants"})
            if (shard.value(key, nlohmann::json()) != doc.value(key, nlohmann::json()))
                throw InputError(file.string() + ": its " + key + " is " + shard.value(key, nlohmann::json()).dump() + ", but " +
                                 first_file + "'s is " + doc.value(key, nlohmann::json()).dump() + ": shards must come from one sweep");
        int index = 0, count = 0;
        if (shard_of(shard, index, count)) {
            shards.push_back({index, count, file.string()});
        } else {
            every_shard_known = false;
        }
        if (shard.contains("stability") && !shard["stability"].empty()) doc["stability"] = shard["stability"];
        if (shard.contains("references")) doc["references"].merge_patch(shard["references"]);
        for (size_t i = 0; i < shard["rows"].size(); ++i) {
            const nlohmann::json& j = shard["rows"][i];
            rows.push_back(row_from_json(j, file.string() + ": rows[" + std::to_string(i) + "]"));
            const Row& r = rows.back();
            const auto [it, added] = source.emplace(std::make_tuple(r.scene, r.shading, r.tessellation, r.detail), file.string());
            if (!added)
                throw InputError(file.string() + ": " + r.scene + " " + r.shading + " at " + level_text(r) + " is also in " + it->second +
                                 " (a shard named twice?)");
            all_rows.push_back(j);
            // A row from before the count gets its 0, and one from before the spread its median for both ends.
            const nlohmann::json read = row_json(r);
            for (const char* key : {"nonfinite_pixels", "wall_ms_p10", "wall_ms_p90", "timed_frames"}) all_rows.back()[key] = read[key];
        }
        if (std::filesystem::exists(std::filesystem::path(dir) / "images"))
            std::filesystem::copy(std::filesystem::path(dir) / "images", out / "images",
                                  std::filesystem::copy_options::update_existing | std::filesystem::copy_options::recursive);
    }
    // Shards of one sweep, every one of them: a missing shard left its configurations out of the
    // report (and could change its recommendation) without a word.
    if (every_shard_known && !shards.empty()) {
        const int count = shards.front().count;
        std::vector<std::string> file_of(static_cast<size_t>(count));
        for (const Shard& sh : shards) {
            if (sh.count != count)
                throw InputError(sh.file + ": shard " + std::to_string(sh.index) + "/" + std::to_string(sh.count) + ", but " +
                                 shards.front().file + "'s is of " + std::to_string(count) + ": shards must come from one sweep");
            if (!file_of[size_t(sh.index)].empty())
                throw InputError(sh.file + ": shard " + std::to_string(sh.index) + "/" + std::to_string(count) + " is also " +
                                 file_of[size_t(sh.index)] + " (a shard named twice?)");
            file_of[size_t(sh.index)] = sh.file;
        }
        for (int i = 0; i < count; ++i)
            if (file_of[size_t(i)].empty())
                throw InputError("--merge: shard " + std::to_string(i) + "/" + std::to_string(count) + " is missing (" +
                                 std::to_string(shards.size()) + " of " + std::to_string(count) + " given): merge every shard of the sweep");
    }
    doc["rows"] = all_rows;
    doc["recommendation"] = recommendation_json(rows, a.target_error);
    doc["shard"] = "merged from " + std::to_string(a.merge.size());
    doc["complete"] = true;  // every shard was
    doc.erase("done");
    doc.erase("configurations");
    write_outputs(out, doc, rows, !a.no_charts);
    print_recommendation(rows, a.target_error);
    return 0;
}

// The sweep, written into `out` (the staging folder).
int run_sweep(const CompareArgs& a, const std::filesystem::path& out) {
    SweepSettings settings;
    parse_size(a.size, settings.width, settings.height);
    settings.timing.min_frames = a.frames;
    const std::vector<Variant> variants = parse_variants(a);
    const std::vector<int> levels = parse_levels(a.tessellations);
    const std::vector<double> details = parse_details(a.details);
    settings.finest_level = *std::max_element(levels.begin(), levels.end());
    int shard = 0, shards = 1;
    parse_shard(a.shard, shard, shards);
    make_folder(out / "images");
    std::vector<SweepScene> scenes;
    if (a.scenes.empty()) scenes = builtin_scenes(out / "scenes", details);
    for (const std::string& s : a.scenes) {
        SweepScene scene = load_sweep_scene(s, details);
        // Rows and images are keyed by the scene's name, its file's stem, as they are by a variant's.
        if (std::any_of(scenes.begin(), scenes.end(), [&](const SweepScene& e) { return e.name == scene.name; }))
            throw InputError(s + ": named " + scene.name + " as an earlier scene is (scenes are told apart by file name)");
        scenes.push_back(std::move(scene));
    }

    // Every configuration in a fixed order, so that shards agree on who runs what.
    struct Config { size_t scene, variant; Level level; };
    std::vector<Config> configs;
    std::vector<std::vector<Level>> scene_levels;
    for (size_t s = 0; s < scenes.size(); ++s) {
        std::vector<double> skipped;
        scene_levels.push_back(sweep_levels(scenes[s], levels, details, &skipped));
        for (double d : skipped) {
            std::string why;
            for (const auto& chain : scenes[s].chains)
                if (chain && !chain->stall.empty()) why = chain->stall;
            std::fprintf(stderr, "shadelab: %s: no level at detail %s (%s)\n", scenes[s].source.c_str(), share_text(d).c_str(), why.c_str());
        }
        for (size_t v = 0; v < variants.size(); ++v)
            for (const Level& level : scene_levels[s]) configs.push_back({s, v, level});
    }
    std::vector<Config> mine;
    for (size_t c = 0; c < configs.size(); ++c)
        if (int(c % size_t(shards)) == shard) mine.push_back(configs[c]);
    bool stability = a.sweep_light > 0 && shard == 0 && !scene_levels.front().empty();
    if (stability) {
        // The arc turns the first light of the first scene, which must be a point light.
        const Scene& first = scenes.front().scene;
        if (first.lights.empty() || first.lights[0].type != LightType::Point) {
            std::fprintf(stderr, "shadelab: no light arc: the first light of %s is not a point light\n", scenes.front().source.c_str());
            stability = false;
        }
    }

    const char* validation = std::getenv("SHADELAB_VALIDATION");
    std::vector<Row> rows;
    size_t total = 0, done = 0;  // configurations (the light arc counts as one)
    nlohmann::json row_docs = nlohmann::json::array(), stability_doc = nlohmann::json::array(), references = nlohmann::json::object();
    std::string device, metrics;
    {
        Context ctx = create_context({a.device, validation && std::string(validation) != "0" && *validation, {}, {}});
        const AtScopeEnd close{[&] { destroy_context(ctx); }};
        device = ctx.properties.deviceName;
        MetricsPass pass;
        const AtScopeEnd destroy_pass{[&] { destroy_metrics_pass(ctx, pass); }};
        if (a.metrics == "gpu" && !metrics_pass_supported(ctx))
            std::fprintf(stderr, "shadelab: %s cannot run the metrics pass (it needs shaderFloat64 and storage images of R32G32_UINT): "
                                 "the metrics are computed on the CPU\n", device.c_str());
        else if (a.metrics == "gpu")
            pass = create_metrics_pass(ctx, {settings.width, settings.height});
        settings.metrics = pass.layout ? &pass : nullptr;
        PipelineStore pipelines = create_pipeline_store(ctx);
        const AtScopeEnd destroy_pipelines{[&] { destroy_pipeline_store(ctx, pipelines); }};
        settings.pipelines = &pipelines;
        metrics = settings.metrics ? "gpu" : "cpu";
        std::map<std::pair<size_t, std::string>, Reference> cache;  // (scene, model) -> reference
        std::set<size_t> timed;  // the scenes with a configuration here: each is timed, after its accuracy, as one more step
        for (const Config& c : mine) timed.insert(c.scene);
        total = mine.size() + (stability ? 1 : 0);
        size_t step = 0;  // the progress bar's: the configurations, each scene's timing and the arc
        Progress shown{a.quiet, mine.size() + timed.size() + (stability ? 1 : 0)};
        for (const Config& c : mine) {
            if (interrupt_signal()) break;  // Ctrl-C or SIGTERM: stop here, and write what is done
            const SweepScene& scene = scenes[c.scene];
            const Variant& variant = variants[c.variant];
            const std::string label = scene.name + " " + variant.name + " " + level_stem(scene, c.level);
            progress(shown, step, scene.name, label);
            const std::string model = variant.shading == Shading::BlinnPhong ? "blinn-phong" : "phong";
            auto it = cache.find({c.scene, model});
            if (it == cache.end()) {
                it = cache.emplace(std::pair{c.scene, model}, make_reference(ctx, scene, variant, settings)).first;
                write_png(out / image_name(scene.name, "reference-" + model), it->second.shot.color, Encoding::Linear);
                references[scene.name]["purpose"] = scene.purpose;
                references[scene.name]["reference"][model] = it->second.kind;
            }
            Shot shot;
            Row row = measure(ctx, scene, variant, c.level, it->second, settings, shot);
            const std::string stem = variant.name + "-" + level_stem(scene, c.level);
            write_png(out / image_name(scene.name, stem), shot.color, Encoding::Linear);
            write_png(out / image_name(scene.name, stem + "-heat"), shot.heat, shot.color.width, shot.color.height);
            nlohmann::json j = row_json(row);
            j["image"] = image_name(scene.name, stem);
            j["heat_image"] = image_name(scene.name, stem + "-heat");
            j["reference_image"] = image_name(scene.name, "reference-" + model);
            row_docs.push_back(j);
            rows.push_back(std::move(row));
            ++done;
            ++step;
        }
        // Speed: each scene's configurations timed together (time_together), rows[i] being mine[i]'s.
        // After an interrupt only the configurations measured so far are timed (a scene's timing is
        // bounded by its rule's max_ms per configuration), so that each row written is whole.
        for (size_t s : timed) {
            std::vector<TimingJob> jobs;
            for (size_t i = 0; i < rows.size(); ++i)
                if (mine[i].scene == s) jobs.push_back({&scenes[s], &variants[mine[i].variant], mine[i].level, &rows[i]});
            if (jobs.empty()) continue;
            progress(shown, step, "timing " + scenes[s].name, "timing " + scenes[s].name);
            time_together(ctx, jobs, settings);
            for (size_t i = 0; i < rows.size(); ++i)
                if (mine[i].scene == s) row_docs[i].update(row_json(rows[i]));
            ++step;
        }
        if (stability && !interrupt_signal()) {
            // The scene where popping shows: the built-in highlight sphere, else the first one given.
            const SweepScene& scene = scenes.front();
            const Level level = arc_level(scene, scene_levels.front());
            const std::string arc = "light arc " + scene.name + " " + level_stem(scene, level);
            progress(shown, step, arc, arc);
            for (const StabilitySeries& s : light_sweep(ctx, scene, variants, level, a.sweep_light, 120.0, settings)) {
                nlohmann::json j = stability_json(s);
                j["scene"] = scene.name;
                j["tessellation"] = has_primitives(scene) ? nlohmann::json(level.tessellation) : nlohmann::json(nullptr);
                j["detail"] = has_files(scene) ? nlohmann::json(level.detail) : nlohmann::json(nullptr);
                stability_doc.push_back(j);
            }
            ++done;
            ++step;
        }
        progress(shown, step, "", interrupt_signal() ? "interrupted" : "done");
        if (done < total && !a.quiet && shown.terminal) std::fprintf(stderr, "\n");
    }

    // What the sweep was, for --merge to hold its shards to: each scene's source and each variant's name.
    nlohmann::json scene_names = nlohmann::json::array(), variant_names = nlohmann::json::array();
    for (const SweepScene& scene : scenes) scene_names.push_back(scene.source);
    for (const Variant& v : variants) variant_names.push_back(v.name);
    nlohmann::json doc = {{"device", device},
                          {"width", settings.width},
                          {"height", settings.height},
                          {"frames", settings.timing.min_frames},
                          {"timing", timing_json(settings.timing)},
                          {"metrics", metrics},
                          {"tessellations", levels},
                          {"details", details},
                          {"scenes", scene_names},
                          {"variants", variant_names},
                          {"shard", std::to_string(shard) + "/" + std::to_string(shards)},
                          {"complete", done == total},
                          {"done", done},
                          {"configurations", total},
                          {"references", references},
                          {"rows", row_docs},
                          {"stability", stability_doc},
                          {"recommendation", recommendation_json(rows, a.target_error)}};
    write_outputs(out, doc, rows, !a.no_charts);
    print_recommendation(rows, a.target_error);
    if (const int signal = interrupt_signal(); signal && done < total) {
        std::fprintf(stderr, "shadelab: interrupted by %s after %zu of %zu configurations: %s holds those, marked \"complete\": false\n",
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

int run_compare(const CompareArgs& a) {
    // Checked here rather than by CLI::PositiveNumber, whose message prints the range up to DBL_MAX.
    if (!(a.target_error > 0) || !std::isfinite(a.target_error))
        throw InputError("--target-error: must be a positive, finite RMSE such as 0.01");
    if (a.metrics != "gpu" && a.metrics != "cpu") throw InputError("--metrics " + a.metrics + ": expected gpu or cpu");
    // The run is written beside --out and swapped in once it is whole (util/output_folder.h). A sweep
    // stops at its next configuration on Ctrl-C or SIGTERM, and writes what it has done.
    if (a.merge.empty()) stop_on_interrupt();
    return run_in_output_folder(a.out, kCompareFiles, [&](const std::filesystem::path& out) {
        return a.merge.empty() ? run_sweep(a, out) : run_merge(a, out);
    });
}

} // namespace shadelab
