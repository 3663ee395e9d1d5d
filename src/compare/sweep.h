// One configuration of `shadelab compare` measured: speed (wall clock, GPU timestamps, invocations)
// and accuracy against the reference (image metrics and the highlight), plus the light-arc stability sweep.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "compare/scenes.h"
#include "compare/timing.h"
#include "image/metrics.h"
#include "render/renderer.h"

namespace shadelab {

struct MetricsPass;

// A shading variant: a built-in one, or a user's fragment shader run with phong.vert's inputs.
struct Variant {
    std::string name;
    Shading shading = Shading::Phong;  // pipeline layout (and, for the reference, Blinn or not)
    std::vector<uint32_t> frag;        // user variant: SPIR-V without and with WRITE_ID
    std::vector<uint32_t> frag_ids;
};

struct SweepSettings {
    uint32_t width = 256, height = 256;
    TimingRule timing;           // how long each configuration is timed (time_together)
    // Primitives in a scene without an analytic form: drawn for the reference at this many times the
    // finest tessellation swept (meshes from files: as authored).
    int reference_factor = 4;
    int finest_level = 256;
    // Where the error figures, the heat maps and the highlights are computed: on the device by this
    // pass (gpu/metrics_pass.h), of the sweep's size, from the frames where they lie; or, where it is
    // null, on the CPU after a readback (image/metrics.h), the oracle the pass is held to.
    MetricsPass* metrics = nullptr;
    // Where every renderer of the sweep takes its pipeline (RenderOptions::pipelines): each is built once
    // for the run, not once for each picture. Null: each renderer builds its own.
    PipelineStore* pipelines = nullptr;
};

// A rendered picture, and its specular-only twin's highlight; measured against a reference where it has one.
struct Shot {
    ImageF color;
    Coverage coverage;          // on the CPU only: what a reference's pictures are compared on
    Highlight highlight;
    ErrorMetrics error;         // against the reference (measure); empty in a reference's own shot
    std::vector<uint8_t> heat;  // RGBA8 at the sweep's size: heat_map against the reference (measure)
};

// The reference of one scene for one lighting model (Phong's R or Blinn's H), made once and reused.
struct Reference {
    Shot shot;
    std::string kind;  // "analytic ray-cast", "phong as authored", "phong at tessellation N", ...
    std::shared_ptr<const RenderTarget> frame;  // with the metrics pass: its colour and IDs on the device
};

struct Row {
    std::string scene, shading;
    int tessellation = 0;     // of the scene's primitives; 0 in a scene without any
    double detail = 0;        // the share of authored triangles of its meshes from files; 0 in a scene without any
    double geometric_error_px = 0;  // the largest of its meshes from files' (mesh/lod.h), in pixels of this image
    uint64_t triangles = 0, vertex_bytes = 0, index_bytes = 0;
    double wall_ms = 0, gpu_ms = 0;           // medians of the timed frames
    double wall_ms_p10 = 0, wall_ms_p90 = 0;  // their wall times' spread
    int timed_frames = 0;
    uint64_t vertex_invocations = 0, fragment_invocations = 0;
    ErrorMetrics error;
    double peak_err = 0, centroid_px = 0;
    std::string reference;
};

// The reference of `scene` for `variant`'s lighting model.
Reference make_reference(Context& ctx, const SweepScene& scene, const Variant& variant, const SweepSettings& settings);

// Measures one configuration's accuracy; `shot` receives the variant's pictures. Its speed is
// time_together's.
Row measure(Context& ctx, const SweepScene& scene, const Variant& variant, const Level& level, const Reference& reference,
            const SweepSettings& settings, Shot& shot);

// One configuration to time, `scene` at `level` in `variant`, and the row its speed goes into.
struct TimingJob {
    const SweepScene* scene;
    const Variant* variant;
    Level level;
    Row* row;
};

// Times the jobs together: after a warm-up frame of each (the shader JIT), in rounds of a frame of
// each, each until settings.timing says its frames are enough. A load on the machine that comes and
// goes meanwhile then falls on all of them alike, where one timed after another would meet it in some
// and not in others; configurations of a like cost, which the recommendation must tell apart, leave
// the rounds at about the same time. Fills each row's wall_ms (the median), wall_ms_p10 and
// wall_ms_p90, timed_frames, gpu_ms (the median), invocations (a frame's) and the bytes of its meshes.
// As many are timed together as their render targets fit in 512 MiB; more, in groups of that many,
// one after another.
void time_together(Context& ctx, const std::vector<TimingJob>& jobs, const SweepSettings& settings);

// The light-arc sweep: the scene's first light rotated about the world Y axis through the eye,
// from -arc/2 to +arc/2 degrees in `steps` steps, over the scene at `level`.
struct StabilitySeries {
    std::string shading;
    std::vector<double> angle_deg, peak, centroid_x, centroid_y;  // per step; centroid NaN where no highlight
    std::vector<double> centroid_err_px;  // distance to the reference's, per step; NaN where either has none
    double peak_cv = 0;          // coefficient of variation of the peak over the steps
    double jitter_px = 0;        // RMS of the centroid path's second difference (steps with a highlight):
                                 // popping, not the steady motion that follows the light
    double mean_centroid_err_px = 0;  // over the steps where both have a highlight
};
std::vector<StabilitySeries> light_sweep(Context& ctx, const SweepScene& scene, const std::vector<Variant>& variants, const Level& level,
                                         int steps, double arc_deg, const SweepSettings& settings);

} // namespace shadelab
