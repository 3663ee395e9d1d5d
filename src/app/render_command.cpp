#include "app/render_command.h"

#include <chrono>
#include <future>
#include <optional>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <nlohmann/json.hpp>

#include "render/auto_tessellation.h"
#include "render/renderer.h"
#include "scene/scene_json.h"
#include "util/error.h"
#include "util/scope.h"
#include "util/size.h"

namespace shadelab {

void add_render_command(CLI::App& app, RenderArgs& a) {
    CLI::App* cmd = app.add_subcommand("render", "Render a scene headless to a PNG");
    cmd->add_option("scene", a.scene, "Scene file (.json) or mesh (.obj); default: the built-in sphere scene");
    cmd->add_option("--shading", a.shading, "flat | gouraud | phong | blinn-phong (default: the scene's)");
    cmd->add_option("--size", a.size, "Image size WxH")->capture_default_str();
    cmd->add_option("--output,-o", a.output, "PNG file to write")->capture_default_str();
    cmd->add_option("--encoding", a.encoding, "linear: round(255*I); srgb: encoded for display")
        ->check(CLI::IsMember({"linear", "srgb"}))
        ->capture_default_str();
    cmd->add_option("--frames", a.frames, "Frames to render; with more than one, the first is an untimed warm-up")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    cmd->add_flag("--stats", a.stats, "Print timing, invocation and NaN statistics as one JSON object");
    cmd->add_option("--device", a.device, "Vulkan device: an index or part of its name (default: first discrete GPU, else any)");
}

namespace {

// Each mesh from a file's level of detail, for --stats: which level, its triangles and its error.
nlohmann::json detail_json(const PreparedScene& scene) {
    nlohmann::json out = nlohmann::json::array();
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const MeshSpec& spec = scene.scene.objects[i].mesh;
        if (spec.primitive != Primitive::File) continue;
        const DetailChoice& d = scene.objects[i].detail;
        out.push_back({{"object", i},
                       {"auto", spec.auto_detail},
                       {"share", d.share},
                       {"triangles", scene.objects[i].mesh.triangle_count()},
                       {"authored_triangles", d.authored_triangles},
                       {"error", d.error},
                       {"error_px", d.error_px},
                       {"sloppy", d.sloppy}});
    }
    return out;
}

bool validation_from_env() {
    const char* v = std::getenv("SHADELAB_VALIDATION");
    return v && std::string(v) != "0" && std::string(v) != "";
}

} // namespace

int run_render(const RenderArgs& a) {
    // Where a cold start goes, for --stats: each phase's wall time in ms.
    using Clock = std::chrono::steady_clock;
    auto last = Clock::now();
    nlohmann::json phases;
    auto phase = [&](const char* name) {
        const auto now = Clock::now();
        phases[name] = std::chrono::duration<double, std::milli>(now - last).count();
        last = now;
    };
    RenderOptions options;
    parse_size(a.size, options.width, options.height);
    // Writing the PNG over the scene it was rendered from would lose the scene without a word.
    std::error_code ec;
    if (!a.scene.empty() && std::filesystem::equivalent(a.scene, a.output, ec))
        throw InputError("--output " + a.output + ": is the scene being rendered (" + a.scene + ")");
    // Vulkan starts on a thread of its own (the loader, every installed driver, LLVM: most of a cold
    // start) while this one reads and meshes the scene. A bad scene is still reported as such, after
    // the context is closed again, whatever the context made of its own start.
    std::future<Context> starting =
        std::async(std::launch::async, [&a] { return create_context({a.device, validation_from_env(), {}, {}}); });
    PreparedScene scene;
    size_t triangles = 0;
    PrepareOptions prepare;
    prepare.view_height = int(options.height);  // for "detail": "auto"
    try {
        scene = load_prepared(a.scene, prepare);
        options.shading = scene.scene.shading;
        if (!a.shading.empty() && !parse_shading(a.shading, options.shading))
            throw InputError("--shading " + a.shading + ": unknown shading (flat, gouraud, phong, blinn-phong)");
        // "tessellation": "auto" depends on the variant and the image size, known only now.
        bool any_auto = false;
        for (const Object& o : scene.scene.objects) any_auto = any_auto || o.mesh.auto_tessellation;
        prepare.source = a.scene;
        prepare.chains = chains_of(scene);  // meshes from files are read and simplified once
        if (any_auto)
            scene = prepare_scene(resolve_auto_tessellation(scene.scene, options.shading, int(options.width), int(options.height)), prepare);
        for (const PreparedObject& o : scene.objects) triangles += o.mesh.triangle_count();
    } catch (...) {
        try {
            Context started = starting.get();
            destroy_context(started);
        } catch (...) {
        }
        throw;
    }
    const nlohmann::json detail = detail_json(scene);
    const Encoding encoding = a.encoding == "srgb" ? Encoding::Srgb : Encoding::Linear;
    phase("scene_ms");
    nlohmann::json stats;
    int64_t nan_pixels = 0;
    std::optional<uint64_t> covered;  // unknown where it need not be counted, and then at least 1
    // The PNG is deflated and written on a thread of its own while Vulkan shuts down: neither needs the other.
    std::future<void> png;
    double png_ms = 0;
    {
        Context ctx = starting.get();
        const AtScopeEnd close{[&] { destroy_context(ctx); }};
        phase("context_ms");
        Renderer renderer = create_renderer(ctx, std::move(scene), options);
        const AtScopeEnd destroy{[&] { destroy_renderer(renderer); }};
        phase("renderer_ms");
        FrameTimes times = render_frames(renderer, a.frames);
        phase("frames_ms");
        // Counted and encoded where the frame lies (color_rows), before the renderer is destroyed; only
        // the deflate runs beside the teardown.
        const FloatRows frame = color_rows(renderer);
        nan_pixels = count_nonfinite(frame);
        std::vector<uint8_t> rgba8 = encode_rgba8(frame, encoding);
        phase("readback_ms");
        // Counted from the depth image only where --stats asks for the figure, or where the frame's
        // statistics show no fragment shaded (or the device has none): a fragment shaded lies in 0..1
        // in depth, which fails the test (LESS) against the clear value 1 only at exactly 1, so such a
        // frame covers a pixel. The copy costs a submission (1 to 12 ms at 512x512 on lavapipe) that
        // a normal render need not pay.
        if (a.stats || times.fragment_invocations == 0) covered = covered_pixels(renderer);
        phase("covered_ms");
        png = std::async(std::launch::async, [&a, &png_ms, &options, rgba8 = std::move(rgba8)] {
            const auto t0 = Clock::now();
            write_png(a.output, rgba8, int(options.width), int(options.height));
            png_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        });
        // With more than one frame the first carries the shader JIT: report it apart.
        const double first_ms = times.wall_ms.front();
        if (times.wall_ms.size() > 1) {
            times.wall_ms.erase(times.wall_ms.begin());
            times.gpu_ms.erase(times.gpu_ms.begin());
        }
        stats = {{"device", ctx.properties.deviceName},
                 {"width", options.width},
                 {"height", options.height},
                 {"shading", to_string(options.shading)},
                 {"lights", renderer.scene.scene.lights.size()},
                 {"triangles", triangles},
                 {"frames", a.frames},
                 {"timed_frames", times.wall_ms.size()},
                 {"first_frame_ms", first_ms},
                 {"wall_ms_median", median(times.wall_ms)},
                 {"gpu_ms_median", median(times.gpu_ms)},
                 {"vertex_invocations", times.vertex_invocations},
                 {"fragment_invocations", times.fragment_invocations},
                 {"nan_pixels", nan_pixels},
                 {"covered_pixels", covered.value_or(0)},
                 {"detail", detail},
                 {"encoding", a.encoding},
                 {"output", a.output}};
    }
    phase("teardown_ms");
    png.get();  // rethrows a failure to write
    phase("png_wait_ms");
    phases["png_ms"] = png_ms;
    stats["phases"] = phases;

    if (a.stats) std::printf("%s\n", stats.dump(2).c_str());
    // A picture of the background alone is no error (the camera may look away on purpose), but it is
    // rarely what was meant, and nothing in the PNG's bytes says why.
    if (covered == 0u)
        std::fprintf(stderr, "shadelab: warning: %s: no object covers any pixel of %s (it shows only the background)\n",
                     a.scene.empty() ? "the default scene" : a.scene.c_str(), a.output.c_str());
    if (int n = validation_message_count(); n > 0) {
        std::fprintf(stderr, "shadelab: %d validation messages\n", n);
        return 3;
    }
    return 0;
}

} // namespace shadelab
