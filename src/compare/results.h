// The results of a sweep as files: one row per configuration in CSV and JSON, the recommendation
// under an error target, and reading a shard's JSON back for --merge.
#pragma once
#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/sweep.h"

namespace shadelab {

// "tessellation 16", "detail 1/4", or "tessellation 16, detail 1/4", as the row has them.
std::string level_text(const Row& row);

nlohmann::json row_json(const Row& row);
// Throws InputError naming `where` if a field is missing or has the wrong type.
Row row_from_json(const nlohmann::json& j, const std::string& where);
nlohmann::json stability_json(const StabilitySeries& s);
// The rule that stopped each row's timing, for the results to say.
nlohmann::json timing_json(const TimingRule& rule);

// The contract's columns first, then the rest.
void write_csv(const std::filesystem::path& path, const std::vector<Row>& rows);

// Two costs (a row's wall_ms_p10, timing.h's kCostQuantile) within this ratio of each other, the
// larger at most 1 + kTimingNoise times the smaller, are within the timing noise: how far the cost of
// one configuration against another's of a like cost moves between sweeps on a loaded machine.
constexpr double kTimingNoise = 0.10;

// Per scene, among the rows whose RMSE is at most `target`, with no non-finite pixel, and more pixels
// compared than covered by one image only: those within the timing noise of the one that costs least,
// and of those the one with the fewest vertex + fragment invocations, then the fewest triangles, then
// the first in `rows`. Each is held to the one least cost, so the choice depends on the order of the
// rows only in that last tie. Nothing for a scene where no row meets the target.
struct Recommendation {
    std::string scene;
    std::optional<Row> row;
    std::string reason;  // how the row was chosen, in words
};
std::vector<Recommendation> recommend(const std::vector<Row>& rows, double target);

// Per scene and variant, by the same rule among that variant's rows alone: the tessellation, or the level
// of detail, each variant needs. In the order of the scenes' first rows, then of the variants'.
struct VariantRecommendation {
    std::string scene, shading;
    std::optional<Row> row;
    std::string reason;
};
std::vector<VariantRecommendation> recommend_per_variant(const std::vector<Row>& rows, double target);

// Both, with the target and the rule, as results.json's "recommendation".
nlohmann::json recommendation_json(const std::vector<Row>& rows, double target);

} // namespace shadelab
