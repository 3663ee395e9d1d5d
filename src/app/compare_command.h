// `shadelab compare`: a sweep of scenes x shading variants x levels (tessellations of primitives, levels
// of detail of meshes from files) against a reference,
// written as CSV, JSON, images, charts and an HTML report.
#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace shadelab {

struct CompareArgs {
    std::vector<std::string> scenes;  // empty: the built-in set
    std::string shading = "flat,gouraud,phong,blinn-phong";
    std::string tessellations;        // empty: 6 levels from 8 to 256
    std::string details;              // empty: 1, 1/2, ... 1/64
    std::string size = "256x256";
    int frames = 5;
    std::string out = "compare-out";
    double target_error = 0.01;
    int sweep_light = 90;             // 0: no stability sweep
    std::vector<std::string> variants;  // user fragment shaders
    std::string shard;                // "i/n"
    std::vector<std::string> merge;   // shard folders to join
    std::string metrics = "gpu";      // "gpu": the metrics pass; "cpu": after a readback
    bool quiet = false;
    bool no_charts = false;
    std::string device;
};

void add_compare_command(CLI::App& app, CompareArgs& args);
// Throws InputError or EnvironmentError; returns the exit code otherwise.
int run_compare(const CompareArgs& args);

} // namespace shadelab
