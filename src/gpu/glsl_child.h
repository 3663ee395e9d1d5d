// The run-time GLSL compiler, bounded in memory and time: what `--variant` and the viewer's hot reload
// compile with. glslang's preprocessor expands #defines inside the library, where nothing can stop it
// (a macro that doubles at each level took 17 GB), and fork() is unsafe once lavapipe has started its
// threads. So the compile runs in a child process, shadelab itself exec'd with a hidden subcommand,
// which sets its own limits before it reads the source, under a wall-clock timeout kept by the parent.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "gpu/glsl_compiler.h"

namespace shadelab {

// The hidden subcommand: `shadelab __compile-glsl` (main dispatches it before any other parsing).
inline constexpr const char* kCompileChildCommand = "__compile-glsl";

struct CompileBound {
    size_t memory_mib = 1024;  // address space (RLIMIT_AS); under ASan, its own allocator's limit instead
    double seconds = 10;       // wall clock, and the same in CPU time (RLIMIT_CPU)
    std::filesystem::path executable = "/proc/self/exe";  // a shadelab binary
};

// The bound, with SHADELAB_GLSL_LIMITS=MIB,SECONDS (for a shader that needs more, or a test that
// wants less) in place of the defaults. Throws InputError for a value it cannot read.
CompileBound compile_bound_from_env();

// compile_glsl, in a child process within `bound`. Past the bound the error is the one line
// "NAME: shader too large to compile (…)", saying which bound it passed.
GlslResult compile_glsl_bounded(const std::string& source, const std::string& name, VkShaderStageFlagBits stage,
                                const std::vector<std::filesystem::path>& include_dirs = {},
                                const std::vector<std::string>& defines = {}, const CompileBound& bound = compile_bound_from_env());

// The child's side: `shadelab __compile-glsl MEMORY_MIB SECONDS` reads the request on stdin, compiles
// it and writes the SPIR-V (exit 0) or glslang's messages (exit 10) on stdout.
int run_compile_child(int argc, char** argv);

} // namespace shadelab
