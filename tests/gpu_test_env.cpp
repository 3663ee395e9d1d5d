#include "gpu_test_env.h"

#include <cstdlib>
#include <filesystem>

namespace shadelab::test {
namespace {
Context* g_context = nullptr;
}

Context& gpu() {
    if (!g_context) {
        // Tests always validate; an environment without the layer or a device fails loudly here.
        g_context = new Context(create_context({std::getenv("SHADELAB_DEVICE") ? std::getenv("SHADELAB_DEVICE") : "", true, {}, {}}));
    }
    return *g_context;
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

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    int result = RUN_ALL_TESTS();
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
