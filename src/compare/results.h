// The results of a sweep as files: one row per configuration in CSV and JSON, the recommendation
// under an error target, and reading a shard's JSON back for --merge.
#pragma once
#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/sweep.h"

namespace shadelab {

nlohmann::json row_json(const Row& row);
// Throws InputError naming `where` if a field is missing or has the wrong type.
Row row_from_json(const nlohmann::json& j, const std::string& where);
nlohmann::json stability_json(const StabilitySeries& s);

// The contract's columns first, then the rest.
void write_csv(const std::filesystem::path& path, const std::vector<Row>& rows);

// Per scene, the cheapest row (by wall time, then by vertex + fragment invocations) whose RMSE is at
// most `target`, with no non-finite pixel, and more pixels compared than covered by one image only;
// nothing for a scene where no row meets it.
struct Recommendation {
    std::string scene;
    std::optional<Row> row;
};
std::vector<Recommendation> recommend(const std::vector<Row>& rows, double target);

// Per scene and variant, by the same rule among that variant's rows alone: the tessellation, or the level
// of detail, each variant needs. In the order of the scenes' first rows, then of the variants'.
struct VariantRecommendation {
    std::string scene, shading;
    std::optional<Row> row;
};
std::vector<VariantRecommendation> recommend_per_variant(const std::vector<Row>& rows, double target);

// Both, with the target and the rule, as results.json's "recommendation".
nlohmann::json recommendation_json(const std::vector<Row>& rows, double target);

} // namespace shadelab
