// `shadelab bench`: frame times of each variant over the bunny, a triangle sweep, a pixel sweep and a
// floor, optionally beside glmark2; a table on stdout, bench.json and charts in the output folder.
#pragma once
#include <string>

#include <CLI/CLI.hpp>

namespace shadelab {

struct BenchArgs {
    int frames = 200;  // timed, per variant and scene
    int warmup = 20;
    std::string groups;  // comma-separated; add_bench_command starts it at every group (kBenchGroups)
    std::string shading = "flat,gouraud,phong,blinn-phong";
    std::string bunny = "/usr/share/glmark2/models/bunny.obj";
    std::string target = "unorm8";  // or "float": the colour target's format
    double max_triangles = 1e6;
    int max_size = 2048;
    bool glmark2 = false;
    double glmark2_duration = 5;  // seconds per glmark2 run
    int glmark2_rounds = 3;       // each bunny variant and its glmark2 counterpart, alternating
    std::string out = "bench-results";
    bool no_charts = false;
    std::string device;
};

void add_bench_command(CLI::App& app, BenchArgs& args);
// Throws InputError or EnvironmentError; returns the exit code otherwise.
int run_bench_command(const BenchArgs& args);

} // namespace shadelab
