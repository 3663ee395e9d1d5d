// Reads Wavefront OBJ files with tinyobjloader.
#pragma once
#include <filesystem>
#include <string>

#include "mesh/mesh.h"

namespace shadelab {

// Loads every shape of an OBJ file into one mesh; n-gons are triangulated. If the file has normals for
// every corner, mesh.normals holds them (normalised); if any are missing, or one is zero, mesh.normals is
// empty. A vertex is a (position, normal) pair. Materials and texture coordinates are ignored.
// Throws InputError("FILE:LINE: what is wrong", or "FILE: ...") for a missing or malformed file:
// indices out of range, faces of fewer than 3 vertices, non-finite coordinates, no triangles.
Mesh load_obj(const std::filesystem::path& path);

// The same for OBJ text already in memory, named `name` in messages (what the fuzzer drives).
Mesh parse_obj(const std::string& text, const std::string& name);

} // namespace shadelab
