// shadelab: subcommands, and the mapping of errors to exit codes (0 ok, 1 environment, 2 bad input).
#include <cstdio>

#include <CLI/CLI.hpp>

#include "app/bench_command.h"
#include "app/compare_command.h"
#include "app/render_command.h"
#include "app/view_command.h"
#include "util/allocator.h"
#include "util/error.h"

#ifndef SHADELAB_VERSION  // project(VERSION) in CMakeLists.txt
#define SHADELAB_VERSION "unknown"
#endif

int main(int argc, char** argv) {
    shadelab::tune_allocator();
    // Named, so that the usage lines (and the man page made from them) say "shadelab", not the path it ran from.
    CLI::App app{"shadelab: Phong illumination and flat, Gouraud, Phong and Blinn-Phong shading, on Vulkan", "shadelab"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "shadelab " SHADELAB_VERSION);
    shadelab::RenderArgs render;
    shadelab::add_render_command(app, render);
    shadelab::CompareArgs compare;
    shadelab::add_compare_command(app, compare);
    shadelab::ViewArgs view;
    shadelab::add_view_command(app, view);
    shadelab::BenchArgs bench;
    shadelab::add_bench_command(app, bench);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        // CLI11 says only "A subcommand is required" for a misspelt command, an option before any, or none.
        if (!app.get_subcommands().empty())
            std::fprintf(stderr, "shadelab: %s\n", e.what());
        else if (argc < 2)
            std::fprintf(stderr, "shadelab: a command is required: render, compare, view or bench (--help says more)\n");
        else if (argv[1][0] == '-')
            std::fprintf(stderr, "shadelab: %s: unknown option; options follow a command (render, compare, view, bench)\n", argv[1]);
        else
            std::fprintf(stderr, "shadelab: %s: unknown command (render, compare, view, bench)\n", argv[1]);
        return 2;
    }
    try {
        if (app.got_subcommand("render")) return shadelab::run_render(render);
        if (app.got_subcommand("compare")) return shadelab::run_compare(compare);
        if (app.got_subcommand("view")) return shadelab::run_view(view);
        if (app.got_subcommand("bench")) return shadelab::run_bench_command(bench);
    } catch (const shadelab::InputError& e) {
        std::fprintf(stderr, "shadelab: %s\n", e.what());
        return 2;
    } catch (const shadelab::EnvironmentError& e) {
        std::fprintf(stderr, "shadelab: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "shadelab: internal error: %s\n", e.what());
        return 1;
    }
    return 0;
}
