// Shader hot reload for the viewer: notice when a file in shaders/ changes, and compile a variant's
// shaders from there with glslang at run time. A failure is a message, never an exception.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace shadelab {

struct ShaderWatch {
    std::filesystem::path dir;
    std::map<std::string, std::pair<std::filesystem::file_time_type, uintmax_t>> stamps;  // name -> (mtime, size)
};

// Takes the first snapshot of `dir` (which may not exist: then nothing ever changes).
ShaderWatch watch_shaders(const std::filesystem::path& dir);
// True if a file in the folder changed, appeared or went away since the last snapshot; takes a new one.
bool shaders_changed(ShaderWatch& watch);

struct VariantSpirv {
    std::vector<uint32_t> vert, frag;  // both empty on failure
    std::string error;                 // glslang's "file:line: message" lines; empty on success
    bool ok() const { return error.empty(); }
};

// Compiles DIR/flat|gouraud|phong .vert and .frag (Blinn-Phong uses phong's), resolving includes
// in `dir` first. Without WRITE_ID: the viewer never draws the ID attachment.
VariantSpirv compile_variant(const std::filesystem::path& dir, Shading shading);

} // namespace shadelab
