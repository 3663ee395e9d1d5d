// Writes a Scene as a scene file that scene_json.h reads back to the same Scene (the viewer's "save").
#pragma once
#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace shadelab {

// Every field is spelled out, and each number is written so that it reads back to the same double.
// Only the keys the reader accepts are written: a light gets its position or its direction, and a mesh
// only its primitive's parameters. An OBJ path is written absolute, so the file can be moved.
std::string scene_to_json(const Scene& scene);

// Writes scene_to_json(scene) to `path`. Throws InputError("PATH: cannot write file").
void write_scene(const std::filesystem::path& path, const Scene& scene);

} // namespace shadelab
