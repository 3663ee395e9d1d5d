// The Python scripts that `compare` and `bench` draw their charts with (tools/*.py).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace shadelab {

// `env_var` names the script if it is set; else the copy installed beside the binary
// (PREFIX/share/shadelab/FILE), else the source tree's tools/FILE. Returns an empty path, after one
// line on stderr that says how to point at it, when the one chosen does not exist.
std::filesystem::path find_tool_script(const std::string& file, const char* env_var);

// Runs Debian's /usr/bin/python3 with the script and its arguments (each quoted) and returns the
// exit status, or -1 when it did not exit normally.
int run_tool_script(const std::filesystem::path& script, const std::vector<std::filesystem::path>& args);

} // namespace shadelab
