#include "compare/sweep.h"

#include <algorithm>
#include <cmath>

#include "compare/reference.h"
#include "gpu/metrics_pass.h"
#include "util/error.h"
#include "util/scope.h"

namespace shadelab {
namespace {

RenderOptions options_for(const Variant& v, const SweepSettings& s, bool ids, uint32_t terms) {
    RenderOptions o;
    o.width = s.width;
    o.height = s.height;
    o.shading = v.shading;
    o.terms = terms;
    o.write_ids = ids;
    o.pipelines = s.pipelines;
    if (!v.frag.empty()) o.frag_spirv = ids ? v.frag_ids : v.frag;
    return o;
}

Coverage coverage_of(const Readback& back) {
    Coverage coverage(back.ids.size());
    for (size_t i = 0; i < back.ids.size(); ++i) coverage[i] = back.ids[i].x != 0;
    return coverage;
}

// The last frame's colour, without the IDs read_back would copy and translate too.
ImageF color_of(Renderer& r) {
    const FloatRows rows = color_rows(r);
    ImageF out(rows.width, rows.height);
    for (int y = 0; y < rows.height; ++y) std::copy(rows.row(y), rows.row(y) + rows.width, &out.at(0, y));
    return out;
}

// A frame kept on the device after its renderer is gone, until the last holder lets it go.
std::shared_ptr<const RenderTarget> keep_frame(Context& ctx, Renderer& r) {
    return std::shared_ptr<const RenderTarget>(new RenderTarget(take_target(r)), [&ctx](const RenderTarget* t) {
        RenderTarget owned = *t;
        destroy_target(ctx, owned);
        delete t;
    });
}

// The colour with coverage (from the ID attachment) and the specular-only picture of the same view;
// with a reference, the colour's error against it and the heat map. On the device where the sweep has
// the metrics pass (the frames read back for the colour alone), else on the CPU. `keep` receives the
// colour's frame, for a reference's later measurements on the device.
Shot shoot(Context& ctx, const PreparedScene& scene, RenderOptions colour, RenderOptions specular, const SweepSettings& s,
           const Reference* reference, std::shared_ptr<const RenderTarget>* keep = nullptr) {
    colour.metrics_input = specular.metrics_input = s.metrics != nullptr;
    Renderer c = create_renderer(ctx, scene, colour);
    const AtScopeEnd destroy_colour{[&] { destroy_renderer(c); }};
    render_frames(c, 1);
    Renderer sp = create_renderer(ctx, scene, specular);
    const AtScopeEnd destroy_specular{[&] { destroy_renderer(sp); }};
    render_frames(sp, 1);
    // A reference is measured the way its configurations are: on the device, its frame; on the CPU, its pictures.
    if (reference && (s.metrics ? !reference->frame : reference->shot.coverage.empty()))
        throw EnvironmentError("internal: a reference made for the other metrics path");
    Shot shot;
    if (s.metrics) {
        const MetricsJob job{&c.target, reference ? reference->frame.get() : nullptr, &sp.target, 0.1, reference != nullptr};
        const MetricsResults m = run_metrics(ctx, *s.metrics, job);
        shot.color = color_of(c);
        shot.highlight = m.highlight;
        if (reference) {
            shot.error = m.error;
            shot.heat = read_heat_map(*s.metrics);
        }
        if (keep) *keep = keep_frame(ctx, c);
        return shot;
    }
    const Readback back = read_back(c);
    shot.color = back.color;
    shot.coverage = coverage_of(back);
    shot.highlight = find_highlight(read_back(sp).color, shot.coverage);
    if (reference) {
        const Shot& ref = reference->shot;
        shot.error = compare_images(shot.color, shot.coverage, ref.color, ref.coverage);
        shot.heat = encode_rgba8(heat_map(shot.color, shot.coverage, ref.color, ref.coverage), Encoding::Linear);
    }
    return shot;
}

// The lighting model of a variant's reference: Blinn's for blinn-phong, Phong's for the rest
// (user variants included).
Variant reference_model(const Variant& v) {
    Variant m;
    m.name = v.shading == Shading::BlinnPhong ? "blinn-phong" : "phong";
    m.shading = v.shading == Shading::BlinnPhong ? Shading::BlinnPhong : Shading::Phong;
    return m;
}

// Where a scene without an analytic form is drawn for its reference: its primitives at the reference
// factor times the finest tessellation, its meshes from files as authored.
Level reference_level(const SweepSettings& s) { return {s.finest_level * s.reference_factor, 1.0}; }

// How a scene's reference is drawn, in words (no commas: it is a CSV field): "analytic ray-cast",
// "phong as authored" (meshes from files alone), "phong at tessellation 1024" (primitives alone), or
// "phong at tessellation 1024 with meshes from files as authored".
std::string reference_kind(const SweepScene& scene, const Variant& model, const SweepSettings& s) {
    if (analytic(scene)) return "analytic ray-cast";
    std::string kind = model.name;
    if (has_primitives(scene)) kind += " at tessellation " + std::to_string(reference_level(s).tessellation);
    if (has_files(scene)) kind += has_primitives(scene) ? " with meshes from files as authored" : " as authored";
    return kind;
}

// What a variant's reference is called in a message: "analytic phong reference", or "phong reference
// at tessellation 1024" / "phong reference as authored" for a scene without an analytic form.
std::string reference_name(const SweepScene& scene, const Variant& model, const SweepSettings& s) {
    if (analytic(scene)) return "analytic " + model.name + " reference";
    return model.name + " reference" + reference_kind(scene, model, s).substr(model.name.size());
}

// Runs `work`. An InputError or EnvironmentError from it (a mesh past the device's largest
// allocation, an out-of-memory) is thrown again with `where` in front: a sweep of several scenes,
// variants and levels must say which one failed, and the renderer knows none of them.
template <class Work>
auto labelled(const std::string& where, Work&& work) -> decltype(work()) {
    try {
        return work();
    } catch (const InputError& e) {
        throw InputError(where + ": " + e.what());
    } catch (const EnvironmentError& e) {
        throw EnvironmentError(where + ": " + e.what());
    }
}

// How a variant's reference is drawn, for the sweep and the light arc alike: the scene's surfaces
// ray-cast where they have an analytic form (through bounding boxes, which no level changes), else the
// mesh at the finest level times the reference factor; in either case in the reference's model.
struct ReferenceDraw {
    PreparedScene scene;
    RenderOptions ids, specular;  // the colour with the ID attachment, and the specular term alone
    std::string kind;             // for the results: reference_kind
};

ReferenceDraw reference_draw(const SweepScene& scene, const Variant& model, const SweepSettings& s) {
    ReferenceDraw d{{}, options_for(model, s, true, SHADELAB_TERM_ALL), options_for(model, s, false, SHADELAB_TERM_SPECULAR), {}};
    if (analytic(scene)) {
        d.scene = reference_scene(prepare_at_level(scene, {8, 1.0}));
        d.ids = reference_options(d.ids, model.shading);
        d.specular = reference_options(d.specular, model.shading);
    } else {
        d.scene = prepare_at_level(scene, reference_level(s), int(s.height));
    }
    d.kind = reference_kind(scene, model, s);
    return d;
}

Reference reference_of(Context& ctx, const SweepScene& scene, const Variant& model, const SweepSettings& s) {
    const ReferenceDraw draw = reference_draw(scene, model, s);
    Reference ref;
    ref.shot = shoot(ctx, draw.scene, draw.ids, draw.specular, s, nullptr, &ref.frame);
    ref.kind = draw.kind;
    return ref;
}

Row measure_one(Context& ctx, const SweepScene& scene, const Variant& variant, const Level& level, const Reference& reference,
                const SweepSettings& s, Shot& shot) {
    const PreparedScene prepared = prepare_at_level(scene, level, int(s.height));
    Row row;
    row.scene = scene.name;
    row.shading = variant.name;
    row.tessellation = has_primitives(scene) ? level.tessellation : 0;
    row.detail = has_files(scene) ? level.detail : 0;
    row.reference = reference.kind;
    for (size_t i = 0; i < prepared.objects.size(); ++i) {
        row.triangles += prepared.objects[i].mesh.triangle_count();
        if (prepared.scene.objects[i].mesh.primitive == Primitive::File)
            row.geometric_error_px = std::max(row.geometric_error_px, prepared.objects[i].detail.error_px);
    }

    shot = shoot(ctx, prepared, options_for(variant, s, true, SHADELAB_TERM_ALL), options_for(variant, s, false, SHADELAB_TERM_SPECULAR), s,
                 &reference);
    row.error = shot.error;
    row.peak_err = peak_error(shot.highlight, reference.shot.highlight);
    row.centroid_px = centroid_distance(shot.highlight, reference.shot.highlight);
    return row;
}

} // namespace

Reference make_reference(Context& ctx, const SweepScene& scene, const Variant& variant, const SweepSettings& s) {
    const Variant model = reference_model(variant);
    return labelled(scene.source + ", the " + reference_name(scene, model, s), [&] { return reference_of(ctx, scene, model, s); });
}

Row measure(Context& ctx, const SweepScene& scene, const Variant& variant, const Level& level, const Reference& reference,
            const SweepSettings& s, Shot& shot) {
    return labelled(scene.source + ", " + variant.name + " at " + level_text(scene, level),
                    [&] { return measure_one(ctx, scene, variant, level, reference, s, shot); });
}

namespace {

// The most memory the render targets of the configurations timed together may take: more are timed
// in groups of as many as fit.
constexpr size_t kTogetherBytes = size_t(512) << 20;

// A renderer for speed: without the ID attachment, which would add to the variant's own cost, and into
// the target a frame for the screen has (read back from nothing).
Renderer timed_renderer(Context& ctx, const TimingJob& job, const SweepSettings& s) {
    RenderOptions timed = options_for(*job.variant, s, false, SHADELAB_TERM_ALL);
    timed.mapped_target = false;
    return create_renderer(ctx, prepare_at_level(*job.scene, job.level), timed);
}

void time_group(Context& ctx, const std::vector<TimingJob>& jobs, const SweepSettings& s) {
    std::vector<Renderer> renderers;
    renderers.reserve(jobs.size());
    const AtScopeEnd destroy{[&] { for (Renderer& r : renderers) destroy_renderer(r); }};
    std::vector<std::vector<double>> wall(jobs.size()), gpu(jobs.size());
    for (const TimingJob& job : jobs) {
        renderers.push_back(labelled(job.scene->source + ", " + job.variant->name + " at " + level_text(*job.scene, job.level),
                                     [&] { return timed_renderer(ctx, job, s); }));
        // What the variant's meshes are, as uploaded (flat_mesh's 9 floats a vertex, the others 6): the
        // indices counted once, though the index buffers hold them twice, for the cull (GpuMesh::first).
        Row& row = *job.row;
        row.vertex_bytes = row.index_bytes = 0;
        for (const GpuMesh& m : renderers.back().gpu.meshes) {
            row.vertex_bytes += m.vertex_bytes;
            row.index_bytes += m.all_indices.size() * sizeof(uint32_t);
        }
        // The first frame carries the shader JIT: untimed. Its counts are every frame's.
        const FrameTimes first = render_steady_frame(renderers.back());
        row.vertex_invocations = first.vertex_invocations;
        row.fragment_invocations = first.fragment_invocations;
    }
    // In rounds, a frame of each that the rule does not yet call timed enough.
    std::vector<bool> done(jobs.size(), false);
    for (size_t left = jobs.size(); left > 0;)
        for (size_t i = 0; i < jobs.size(); ++i) {
            if (done[i]) continue;
            const FrameTimes t = render_steady_frame(renderers[i]);
            wall[i].push_back(t.wall_ms.front());
            gpu[i].push_back(t.gpu_ms.front());
            if (timing_done(wall[i], s.timing)) {
                done[i] = true;
                --left;
            }
        }
    for (size_t i = 0; i < jobs.size(); ++i) {
        Row& row = *jobs[i].row;
        row.wall_ms = quantile(wall[i], 0.5);
        row.wall_ms_p10 = quantile(wall[i], 0.1);
        row.wall_ms_p90 = quantile(wall[i], 0.9);
        row.gpu_ms = quantile(gpu[i], 0.5);
        row.timed_frames = int(wall[i].size());
    }
}

} // namespace

void time_together(Context& ctx, const std::vector<TimingJob>& jobs, const SweepSettings& s) {
    const size_t target = size_t(s.width) * s.height * (sizeof(glm::vec4) + sizeof(float));  // colour and depth
    const size_t group = std::max<size_t>(1, kTogetherBytes / target);
    for (size_t first = 0; first < jobs.size(); first += group)
        time_group(ctx, {jobs.begin() + long(first), jobs.begin() + long(std::min(jobs.size(), first + group))}, s);
}

namespace {

// Specular-only pictures of `scene` for each light position, through one renderer whose uniforms
// are rewritten per step; coverage from one ID render (the geometry does not move). Each highlight is
// found on the device where the sweep has the metrics pass, else on the CPU.
std::vector<Highlight> highlights_along(Context& ctx, const PreparedScene& scene, RenderOptions ids, RenderOptions specular,
                                        const std::vector<glm::dvec3>& positions, const SweepSettings& s) {
    ids.metrics_input = specular.metrics_input = s.metrics != nullptr;
    Renderer covered = create_renderer(ctx, scene, ids);
    const AtScopeEnd destroy_covered{[&] { destroy_renderer(covered); }};
    render_frames(covered, 1);
    const Coverage coverage = s.metrics ? Coverage{} : coverage_of(read_back(covered));
    std::vector<Highlight> out;
    RenderOptions moving = specular;
    moving.bake_scene = false;  // the light moves every step: read it from the buffer, not a new pipeline
    Renderer r = create_renderer(ctx, scene, moving);
    const AtScopeEnd destroy{[&] { destroy_renderer(r); }};
    for (const glm::dvec3& p : positions) {
        r.scene.scene.lights[0].position = p;
        update_uniforms(r);
        render_frames(r, 1);
        out.push_back(s.metrics ? run_metrics(ctx, *s.metrics, {&covered.target, nullptr, &r.target}).highlight
                                : find_highlight(read_back(r).color, coverage));
    }
    return out;
}

StabilitySeries summarise(const std::string& name, const std::vector<double>& angles, const std::vector<Highlight>& h,
                          const std::vector<Highlight>& ref) {
    StabilitySeries s;
    s.shading = name;
    s.angle_deg = angles;
    size_t with_highlight = 0;
    for (size_t i = 0; i < h.size(); ++i) {
        s.peak.push_back(h[i].peak);
        // No highlight at this step (flat shading can lose it entirely): no centroid either.
        const double nan = std::nan("");
        s.centroid_x.push_back(h[i].pixels ? h[i].centroid.x : nan);
        s.centroid_y.push_back(h[i].pixels ? h[i].centroid.y : nan);
        if (!h[i].pixels || !ref[i].pixels) {
            s.centroid_err_px.push_back(nan);
            continue;
        }
        s.centroid_err_px.push_back(centroid_distance(h[i], ref[i]));
        s.mean_centroid_err_px += s.centroid_err_px.back();
        ++with_highlight;
    }
    if (with_highlight) s.mean_centroid_err_px /= double(with_highlight);
    s.peak_cv = coefficient_of_variation(s.peak);
    double sum = 0;
    size_t n = 0;
    for (size_t i = 1; i + 1 < h.size(); ++i) {
        if (!h[i - 1].pixels || !h[i].pixels || !h[i + 1].pixels) continue;
        ++n;
        const glm::dvec2 d2 = h[i + 1].centroid - 2.0 * h[i].centroid + h[i - 1].centroid;
        sum += glm::dot(d2, d2);
    }
    s.jitter_px = n ? std::sqrt(sum / double(n)) : 0;
    return s;
}

// `prepared` is `scene` at `level`. An error names the series that failed: its reference's level, or
// the variant's.
std::vector<StabilitySeries> light_arc(Context& ctx, const SweepScene& scene, const PreparedScene& prepared, const Level& level,
                                       const std::vector<Variant>& variants, int steps, double arc_deg, const SweepSettings& s) {
    const glm::dvec3 eye = prepared.scene.camera.eye, p0 = prepared.scene.lights[0].position;
    std::vector<double> angles;
    std::vector<glm::dvec3> positions;
    for (int i = 0; i < steps; ++i) {
        const double a = steps == 1 ? 0.0 : -0.5 * arc_deg + arc_deg * i / (steps - 1);
        const double r = glm::radians(a);
        const glm::dvec3 q = p0 - eye;  // about the vertical line through the eye
        angles.push_back(a);
        positions.push_back(eye + glm::dvec3(q.x * std::cos(r) + q.z * std::sin(r), q.y, -q.x * std::sin(r) + q.z * std::cos(r)));
    }
    std::vector<StabilitySeries> out;
    std::map<Shading, std::vector<Highlight>> references;
    for (const Variant& v : variants) {
        const Variant model = reference_model(v);
        if (!references.count(model.shading)) {
            references[model.shading] = labelled(scene.source + ", the light arc's " + reference_name(scene, model, s), [&] {
                const ReferenceDraw draw = reference_draw(scene, model, s);
                return highlights_along(ctx, draw.scene, draw.ids, draw.specular, positions, s);
            });
            out.push_back(summarise("reference-" + model.name, angles, references[model.shading], references[model.shading]));
        }
        const auto h = labelled(scene.source + ", the light arc, " + v.name + " at " + level_text(scene, level), [&] {
            return highlights_along(ctx, prepared, options_for(v, s, true, SHADELAB_TERM_ALL),
                                    options_for(v, s, false, SHADELAB_TERM_SPECULAR), positions, s);
        });
        out.push_back(summarise(v.name, angles, h, references[model.shading]));
    }
    return out;
}

} // namespace

std::vector<StabilitySeries> light_sweep(Context& ctx, const SweepScene& scene, const std::vector<Variant>& variants, const Level& level,
                                         int steps, double arc_deg, const SweepSettings& s) {
    const PreparedScene prepared = prepare_at_level(scene, level, int(s.height));
    if (prepared.scene.lights.empty() || prepared.scene.lights[0].type != LightType::Point)
        throw InputError(scene.source + ": --sweep-light needs a point light first in the scene");
    return light_arc(ctx, scene, prepared, level, variants, steps, arc_deg, s);
}

} // namespace shadelab
