// Reads a scene from JSON, checking every key, type and range, and filling in the documented defaults.
#pragma once
#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace shadelab {

// Parses a scene. `name` is the file name used in error messages; relative mesh paths resolve against
// `base_dir`. Throws InputError("NAME: json.path: what is wrong") for any malformed or out-of-range input,
// and InputError("NAME:LINE:COL: parse error: ...") for JSON that does not parse.
Scene parse_scene(const std::string& text, const std::string& name, const std::filesystem::path& base_dir);

// Reads and parses a scene file. Throws InputError naming the file if it cannot be read.
Scene load_scene(const std::filesystem::path& path);

// The default scene: what an empty scene file `{}` gives (the seed's sphere, one point light, all three terms).
Scene default_scene();

} // namespace shadelab
