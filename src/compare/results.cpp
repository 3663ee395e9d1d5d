#include "compare/results.h"

#include <cstdio>
#include <fstream>
#include <map>

#include "util/error.h"
#include "util/files.h"

namespace shadelab {

nlohmann::json row_json(const Row& r) {
    return {{"scene", r.scene},
            {"shading", r.shading},
            {"tessellation", r.tessellation},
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
        r.tessellation = j.at("tessellation").get<int>();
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
        "scene,shading,tessellation,triangles,wall_ms,gpu_ms,vertex_invocations,fragment_invocations,rmse,psnr,max_err,"
        "p99_err,over_2,over_8,peak_err,centroid_px,coverage_mismatch,compared_pixels,vertex_bytes,index_bytes,reference,"
        "nonfinite_pixels,wall_ms_p10,wall_ms_p90,timed_frames\n";
    char buf[512];
    for (const Row& r : rows) {
        std::snprintf(buf, sizeof buf, "%s,%s,%d,%llu,%.4f,%.4f,%llu,%llu,%.6g,%.3f,%.6g,%.6g,%.6g,%.6g,%.6g,%.4f,%lld,%lld,%llu,%llu,%s,%lld,%.4f,%.4f,%d\n",
                      r.scene.c_str(), r.shading.c_str(), r.tessellation, (unsigned long long)r.triangles, r.wall_ms, r.gpu_ms,
                      (unsigned long long)r.vertex_invocations, (unsigned long long)r.fragment_invocations, r.error.rmse,
                      r.error.psnr, r.error.max_err, r.error.p99_err, r.error.over_2, r.error.over_8, r.peak_err, r.centroid_px,
                      (long long)r.error.coverage_mismatch, (long long)r.error.compared, (unsigned long long)r.vertex_bytes,
                      (unsigned long long)r.index_bytes, r.reference.c_str(), (long long)r.error.nonfinite,
                      r.wall_ms_p10, r.wall_ms_p90, r.timed_frames);
        out += buf;
    }
    write_file(path, out);
}

std::vector<Recommendation> recommend(const std::vector<Row>& rows, double target) {
    std::vector<Recommendation> out;
    std::map<std::string, size_t> index;
    for (const Row& r : rows) {
        if (!index.count(r.scene)) {
            index[r.scene] = out.size();
            out.push_back({r.scene, std::nullopt});
        }
        // A picture with NaN or Inf in it is broken, however small its error elsewhere. So is one that
        // covers the reference's pixels in fewer places than it misses them or adds others: its RMSE,
        // over the few pixels both cover, says nothing (a variant that discards every pixel compared
        // none, at RMSE 0, and was recommended; so was a camera inside the object).
        if (!(r.error.rmse <= target) || r.error.nonfinite > 0 || r.error.compared <= r.error.coverage_mismatch) continue;
        std::optional<Row>& best = out[index[r.scene]].row;
        const auto cost = [](const Row& x) { return x.vertex_invocations + x.fragment_invocations; };
        if (!best || r.wall_ms < best->wall_ms || (r.wall_ms == best->wall_ms && cost(r) < cost(*best))) best = r;
    }
    return out;
}

nlohmann::json recommendation_json(const std::vector<Recommendation>& recs, double target) {
    nlohmann::json j = {{"target_rmse", target}, {"rule", "per scene, the least wall_ms (then invocations) with rmse <= target and no NaN or Inf pixel"}};
    nlohmann::json scenes = nlohmann::json::object();
    for (const Recommendation& r : recs)
        scenes[r.scene] = r.row ? nlohmann::json{{"shading", r.row->shading},
                                                 {"tessellation", r.row->tessellation},
                                                 {"rmse", r.row->error.rmse},
                                                 {"wall_ms", r.row->wall_ms},
                                                 {"triangles", r.row->triangles}}
                                : nlohmann::json(nullptr);
    j["scenes"] = scenes;
    return j;
}

} // namespace shadelab
