// Reads a scene from JSON, checking every key, type and range, and filling in the documented defaults.
#pragma once
#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace shadelab {

// Scene numbers reach the GPU as floats and get multiplied together (scale, translation, view,
// projection); keeping every input within +-1e6 keeps those products far from float overflow.
inline constexpr double kMaxMagnitude = 1e6;
// A smaller scale or eye-target distance is a typo, not a model, and far smaller ones underflow to zero
// in float and make singular matrices. (An OBJ framed alone is held to both: render/prepare.cpp.)
inline constexpr double kMinLength = 1e-6;

// Parses a scene. `name` is the file name used in error messages; relative mesh paths resolve against
// `base_dir`. Throws InputError("NAME: json.path: what is wrong") for any malformed or out-of-range input,
// and InputError("NAME:LINE:COL: parse error: ...") for JSON that does not parse.
Scene parse_scene(const std::string& text, const std::string& name, const std::filesystem::path& base_dir);

// Reads and parses a scene file. Throws InputError naming the file if it cannot be read.
Scene load_scene(const std::filesystem::path& path);

// The default scene: what an empty scene file `{}` gives (the seed's sphere, one point light, all three terms).
Scene default_scene();

} // namespace shadelab
