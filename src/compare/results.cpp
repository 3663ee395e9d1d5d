#include "compare/results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>

#include "util/error.h"
#include "util/files.h"

namespace shadelab {

namespace {

// A level's number, or null where the scene has nothing on that axis (Row's 0).
nlohmann::json or_null(double v) { return v != 0 ? nlohmann::json(v) : nlohmann::json(nullptr); }
nlohmann::json or_null(int v) { return v != 0 ? nlohmann::json(v) : nlohmann::json(nullptr); }

template <class T>
T from_or_null(const nlohmann::json& j, const char* key) {
    return j.contains(key) && !j.at(key).is_null() ? j.at(key).get<T>() : T(0);
}

} // namespace

std::string level_text(const Row& r) {
    std::string out = r.tessellation ? "tessellation " + std::to_string(r.tessellation) : "";
    if (r.detail != 0) out += (out.empty() ? "" : ", ") + std::string("detail ") + share_text(r.detail);
    return out;
}

nlohmann::json row_json(const Row& r) {
    return {{"scene", r.scene},
            {"shading", r.shading},
            {"tessellation", or_null(r.tessellation)},
            {"detail", or_null(r.detail)},
            {"geometric_error_px", r.detail != 0 ? nlohmann::json(r.geometric_error_px) : nlohmann::json(nullptr)},
            {"triangles", r.triangles},
            {"vertex_bytes", r.vertex_bytes},
            {"index_bytes", r.index_bytes},
            {"wall_ms", r.wall_ms},
            {"gpu_ms", r.gpu_ms},
            {"wall_ms_p10", r.wall_ms_p10},
            {"wall_ms_p90", r.wall_ms_p90},
            {"timed_frames", r.timed_frames},
            {"vertex_invocations", r.vertex_invocations},
            {"fragment_invocations", r.fragment_invocations},
            {"rmse", r.error.rmse},
            {"psnr", r.error.psnr},
            {"max_err", r.error.max_err},
            {"p99_err", r.error.p99_err},
            {"over_2", r.error.over_2},
            {"over_8", r.error.over_8},
            {"peak_err", r.peak_err},
            {"centroid_px", r.centroid_px},
            {"coverage_mismatch", r.error.coverage_mismatch},
            {"nonfinite_pixels", r.error.nonfinite},
            {"compared_pixels", r.error.compared},
            {"reference", r.reference}};
}

Row row_from_json(const nlohmann::json& j, const std::string& where) {
    try {
        Row r;
        r.scene = j.at("scene").get<std::string>();
        r.shading = j.at("shading").get<std::string>();
        r.tessellation = from_or_null<int>(j, "tessellation");
        r.detail = from_or_null<double>(j, "detail");
        r.geometric_error_px = from_or_null<double>(j, "geometric_error_px");
        if (r.tessellation == 0 && r.detail == 0) throw InputError(where + ": neither a tessellation nor a detail");
        r.triangles = j.at("triangles").get<uint64_t>();
        r.vertex_bytes = j.at("vertex_bytes").get<uint64_t>();
        r.index_bytes = j.at("index_bytes").get<uint64_t>();
        r.wall_ms = j.at("wall_ms").get<double>();
        r.gpu_ms = j.at("gpu_ms").get<double>();
        // Absent from results before the spread was kept: a spread of none, from an unknown count.
        r.wall_ms_p10 = j.value("wall_ms_p10", r.wall_ms);
        r.wall_ms_p90 = j.value("wall_ms_p90", r.wall_ms);
        r.timed_frames = j.value("timed_frames", 0);
        r.vertex_invocations = j.at("vertex_invocations").get<uint64_t>();
        r.fragment_invocations = j.at("fragment_invocations").get<uint64_t>();
        r.error.rmse = j.at("rmse").get<double>();
        r.error.psnr = j.at("psnr").get<double>();
        r.error.max_err = j.at("max_err").get<double>();
        r.error.p99_err = j.at("p99_err").get<double>();
        r.error.over_2 = j.at("over_2").get<double>();
        r.error.over_8 = j.at("over_8").get<double>();
        r.peak_err = j.at("peak_err").get<double>();
        r.centroid_px = j.at("centroid_px").get<double>();
        r.error.coverage_mismatch = j.at("coverage_mismatch").get<int64_t>();
        r.error.nonfinite = j.value("nonfinite_pixels", int64_t(0));  // absent from results before it was counted
        r.error.compared = j.at("compared_pixels").get<int64_t>();
        r.reference = j.at("reference").get<std::string>();
        return r;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(where + ": " + e.what());
    }
}

nlohmann::json stability_json(const StabilitySeries& s) {
    return {{"shading", s.shading},
            {"angle_deg", s.angle_deg},
            {"peak", s.peak},
            {"centroid_x", s.centroid_x},
            {"centroid_y", s.centroid_y},
            {"centroid_err_px", s.centroid_err_px},
            {"peak_cv", s.peak_cv},
            {"jitter_px", s.jitter_px},
            {"mean_centroid_err_px", s.mean_centroid_err_px}};
}

nlohmann::json timing_json(const TimingRule& t) {
    return {{"cost_quantile", kCostQuantile}, {"spread", t.spread}, {"min_frames", t.min_frames}, {"max_frames", t.max_frames}, {"max_ms", t.max_ms}};
}

void write_csv(const std::filesystem::path& path, const std::vector<Row>& rows) {
    std::string out =
        "scene,shading,tessellation,detail,geometric_error_px,triangles,wall_ms,gpu_ms,vertex_invocations,fragment_invocations,rmse,"
        "psnr,max_err,p99_err,over_2,over_8,peak_err,centroid_px,coverage_mismatch,compared_pixels,vertex_bytes,index_bytes,reference,"
        "nonfinite_pixels,wall_ms_p10,wall_ms_p90,timed_frames\n";
    for (const Row& r : rows) {
        // A scene without primitives has no tessellation, one without meshes from files no detail: empty.
        char tessellation[16] = "", detail[32] = "", error_px[32] = "";
        if (r.tessellation) std::snprintf(tessellation, sizeof tessellation, "%d", r.tessellation);
        if (r.detail != 0) std::snprintf(detail, sizeof detail, "%.9g", r.detail);
        if (r.detail != 0) std::snprintf(error_px, sizeof error_px, "%.4g", r.geometric_error_px);
        // Sized by a first pass, so that a long scene name or reference is never cut short.
        const auto format = [&](char* buf, size_t size) {
            return std::snprintf(buf, size,
                                 "%s,%s,%s,%s,%s,%llu,%.4f,%.4f,%llu,%llu,%.6g,%.3f,%.6g,%.6g,%.6g,%.6g,%.6g,%.4f,%lld,%lld,%llu,%llu,%s,%lld,"
                                 "%.4f,%.4f,%d\n",
                                 r.scene.c_str(), r.shading.c_str(), tessellation, detail, error_px, (unsigned long long)r.triangles, r.wall_ms,
                                 r.gpu_ms, (unsigned long long)r.vertex_invocations, (unsigned long long)r.fragment_invocations, r.error.rmse,
                                 r.error.psnr, r.error.max_err, r.error.p99_err, r.error.over_2, r.error.over_8, r.peak_err, r.centroid_px,
                                 (long long)r.error.coverage_mismatch, (long long)r.error.compared, (unsigned long long)r.vertex_bytes,
                                 (unsigned long long)r.index_bytes, r.reference.c_str(), (long long)r.error.nonfinite, r.wall_ms_p10,
                                 r.wall_ms_p90, r.timed_frames);
        };
        std::string line(size_t(format(nullptr, 0)) + 1, '\0');
        format(line.data(), line.size());
        line.pop_back();
        out += line;
    }
    write_file(path, out);
}

namespace {

// A picture with NaN or Inf in it is broken, however small its error elsewhere. So is one that covers
// the reference's pixels in fewer places than it misses them or adds others: its RMSE, over the few
// pixels both cover, says nothing (a variant that discards every pixel compared none, at RMSE 0, and
// was recommended; so was a camera inside the object).
bool meets(const Row& r, double target) {
    return r.error.rmse <= target && r.error.nonfinite <= 0 && r.error.compared > r.error.coverage_mismatch;
}

uint64_t invocations(const Row& r) { return r.vertex_invocations + r.fragment_invocations; }

// Its frame times' kCostQuantile, which time_together settles.
static_assert(kCostQuantile == 0.1, "a row's cost is its wall_ms_p10");
double cost(const Row& r) { return r.wall_ms_p10; }

std::string named(const Row& r) { return r.shading + " at " + level_text(r); }

// "10%", "10.1%", "250%": to a tenth below 100%, unless whole.
std::string percent(double ratio) {
    const double v = 100 * ratio;
    char buf[32];
    std::snprintf(buf, sizeof buf, v >= 100 || v == std::floor(v) ? "%.0f%%" : "%.1f%%", v);
    return buf;
}

// The recommendation among `meeting` (in the order of the rows, none empty), and why.
Recommendation choose(const std::string& scene, const std::vector<const Row*>& meeting) {
    const double noise = kTimingNoise;
    const Row* fastest = *std::min_element(meeting.begin(), meeting.end(), [](const Row* a, const Row* b) { return cost(*a) < cost(*b); });
    std::vector<const Row*> within;
    for (const Row* r : meeting)
        if (cost(*r) <= cost(*fastest) * (1 + noise)) within.push_back(r);
    // min_element keeps the first of equals: the first in the rows.
    const auto fewer = [](const Row* a, const Row* b) {
        return std::pair(invocations(*a), a->triangles) < std::pair(invocations(*b), b->triangles);
    };
    const Row* best = *std::min_element(within.begin(), within.end(), fewer);
    std::string reason;
    if (meeting.size() == 1) {
        reason = "the only configuration that meets the target";
    } else if (within.size() == 1) {
        double next = INFINITY;
        for (const Row* r : meeting)
            if (r != best) next = std::min(next, cost(*r));
        reason = "the fastest; the next is " + percent(next / cost(*best) - 1) + " slower, past the timing noise of " + percent(noise);
    } else {
        // What decided among those within the noise: the invocations, else the triangles, else the order.
        const auto ties = [&](auto key) { return std::count_if(within.begin(), within.end(), [&](const Row* r) { return key(*r) == key(*best); }); };
        const std::string by = ties([](const Row& r) { return invocations(r); }) == 1 ? "the fewest invocations"
                               : ties([](const Row& r) { return std::pair(invocations(r), r.triangles); }) == 1
                                   ? "the fewest triangles of those with the fewest invocations"
                                   : "the first swept of those with the fewest invocations and triangles";
        char ms[32];
        std::snprintf(ms, sizeof ms, "%.3f ms", cost(*fastest));
        reason = std::to_string(within.size()) + " configurations are within the timing noise of " + percent(noise) + " of the fastest (" +
                 (best == fastest ? "this one" : named(*fastest) + ", " + ms) + "): " + by;
    }
    return {scene, *best, reason};
}

} // namespace

std::vector<Recommendation> recommend(const std::vector<Row>& rows, double target) {
    std::vector<std::string> scenes;
    std::map<std::string, std::vector<const Row*>> meeting;
    for (const Row& r : rows) {
        if (!meeting.count(r.scene)) scenes.push_back(r.scene);
        std::vector<const Row*>& m = meeting[r.scene];  // made for a scene where none meets the target too
        if (meets(r, target)) m.push_back(&r);
    }
    std::vector<Recommendation> out;
    for (const std::string& scene : scenes)
        out.push_back(meeting[scene].empty() ? Recommendation{scene, std::nullopt, "none of the swept configurations meets the target"}
                                             : choose(scene, meeting[scene]));
    return out;
}

std::vector<VariantRecommendation> recommend_per_variant(const std::vector<Row>& rows, double target) {
    std::vector<std::string> shadings;
    for (const Row& r : rows)
        if (std::find(shadings.begin(), shadings.end(), r.shading) == shadings.end()) shadings.push_back(r.shading);
    std::vector<VariantRecommendation> out;
    for (const std::string& shading : shadings) {
        std::vector<Row> own;
        std::copy_if(rows.begin(), rows.end(), std::back_inserter(own), [&](const Row& r) { return r.shading == shading; });
        for (Recommendation& r : recommend(own, target)) out.push_back({r.scene, shading, std::move(r.row), std::move(r.reason)});
    }
    std::stable_sort(out.begin(), out.end(), [&](const VariantRecommendation& a, const VariantRecommendation& b) {
        const auto first = [&](const std::string& scene) {
            return std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.scene == scene; }) - rows.begin();
        };
        return first(a.scene) < first(b.scene);
    });
    return out;
}

namespace {

nlohmann::json choice_json(const std::optional<Row>& row, const std::string& reason) {
    if (!row) return nullptr;
    return {{"shading", row->shading},
            {"tessellation", or_null(row->tessellation)},
            {"detail", or_null(row->detail)},
            {"rmse", row->error.rmse},
            {"wall_ms", row->wall_ms},
            {"wall_ms_p10", row->wall_ms_p10},
            {"wall_ms_p90", row->wall_ms_p90},
            {"triangles", row->triangles},
            {"reason", reason}};
}

} // namespace

nlohmann::json recommendation_json(const std::vector<Row>& rows, double target) {
    nlohmann::json j = {{"target_rmse", target},
                        {"timing_noise", kTimingNoise},
                        {"rule", "per scene, of the rows with rmse <= target and no NaN or Inf pixel, those whose wall_ms_p10 is within "
                                 "timing_noise of the least; of those the fewest invocations, then triangles, then the first swept"}};
    nlohmann::json scenes = nlohmann::json::object();
    for (const Recommendation& r : recommend(rows, target)) scenes[r.scene] = choice_json(r.row, r.reason);
    j["scenes"] = scenes;
    nlohmann::json per_variant = nlohmann::json::array();
    for (const VariantRecommendation& r : recommend_per_variant(rows, target))
        per_variant.push_back({{"scene", r.scene}, {"shading", r.shading}, {"choice", choice_json(r.row, r.reason)}});
    j["per_variant"] = per_variant;
    return j;
}

} // namespace shadelab
