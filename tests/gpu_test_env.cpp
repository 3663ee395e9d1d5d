#include "gpu_test_env.h"

#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace shadelab::test {
namespace {
Context* g_context = nullptr;
PipelineStore* g_pipelines = nullptr;
}

Context& gpu() {
    if (!g_context) {
        // Tests always validate; an environment without the layer or a device fails loudly here.
        g_context = new Context(create_context({std::getenv("SHADELAB_DEVICE") ? std::getenv("SHADELAB_DEVICE") : "", true, {}, {}}));
    }
    return *g_context;
}

PipelineStore& pipelines() {
    if (!g_pipelines) g_pipelines = new PipelineStore(create_pipeline_store(gpu()));
    return *g_pipelines;
}

std::string output_dir() {
    const char* dir = std::getenv("SHADELAB_TEST_OUT");
    std::string out = dir ? dir : ".";
    std::filesystem::create_directories(out);
    return out;
}

std::string data_dir() {
    const char* dir = std::getenv("SHADELAB_TEST_DATA");
    if (dir) return dir;
    return (std::filesystem::path(__FILE__).parent_path() / "data").string();
}

} // namespace shadelab::test

// The leak check is off in this binary only: see tests/CMakeLists.txt (the validation layer's own leak).
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

int main(int argc, char** argv) {
    // The suite's rules hold however the binary is started: lavapipe on at most 2 raster threads, and a
    // private runtime folder so that the loader does not warn.
    const char* threads = std::getenv("LP_NUM_THREADS");
    if (!threads || std::atoi(threads) > 2 || std::atoi(threads) < 0) setenv("LP_NUM_THREADS", "2", 1);
    if (!std::getenv("XDG_RUNTIME_DIR")) {
        const std::string dir = (std::filesystem::temp_directory_path() / ("shadelab-xdg-" + std::to_string(getuid()))).string();
        std::filesystem::create_directories(dir);
        std::filesystem::permissions(dir, std::filesystem::perms::owner_all, std::filesystem::perm_options::replace);
        setenv("XDG_RUNTIME_DIR", dir.c_str(), 1);
    }
    ::testing::InitGoogleTest(&argc, argv);
    int result = RUN_ALL_TESTS();
    if (shadelab::test::g_pipelines) {
        shadelab::destroy_pipeline_store(*shadelab::test::g_context, *shadelab::test::g_pipelines);
        delete shadelab::test::g_pipelines;
    }
    if (shadelab::test::g_context) {
        shadelab::destroy_context(*shadelab::test::g_context);
        delete shadelab::test::g_context;
    }
    // Messages raised outside any test (for instance at device destruction) fail the run too.
    if (shadelab::validation_message_count() > 0 && result == 0) {
        std::fprintf(stderr, "validation messages were reported\n");
        result = 1;
    }
    return result;
}
