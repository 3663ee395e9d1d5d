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
// The rule that stopped each row's timing, for the results to say.
nlohmann::json timing_json(const TimingRule& rule);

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
nlohmann::json recommendation_json(const std::vector<Recommendation>& recs, double target);

} // namespace shadelab
