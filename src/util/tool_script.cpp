#include "util/tool_script.h"

#include <cstdio>
#include <cstdlib>

#include <sys/wait.h>

#ifndef SHADELAB_SOURCE_DIR  // set by CMakeLists.txt
#define SHADELAB_SOURCE_DIR "."
#endif

namespace shadelab {

std::filesystem::path find_tool_script(const std::string& file, const char* env_var) {
    std::filesystem::path script = std::filesystem::path(SHADELAB_SOURCE_DIR) / "tools" / file;
    std::error_code ec;
    const auto installed = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path().parent_path() / "share/shadelab" / file;
    if (!ec && std::filesystem::exists(installed)) script = installed;
    if (const char* env = std::getenv(env_var)) script = env;
    if (!std::filesystem::exists(script)) {
        std::fprintf(stderr, "shadelab: charts skipped: %s not found (set %s)\n", script.c_str(), env_var);
        return {};
    }
    return script;
}

int run_tool_script(const std::filesystem::path& script, const std::vector<std::filesystem::path>& args) {
    std::string cmd = "/usr/bin/python3 '" + script.string() + "'";
    for (const std::filesystem::path& a : args) cmd += " '" + a.string() + "'";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace shadelab
