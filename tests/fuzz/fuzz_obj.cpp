// Any bytes as an OBJ file: a valid mesh or an InputError, never a crash, a NaN or a bad index.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "mesh/normals.h"
#include "mesh/obj.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        shadelab::Mesh mesh = shadelab::parse_obj(text, "fuzz.obj");
        if (mesh.normals.empty()) shadelab::compute_vertex_normals(mesh, shadelab::NormalMode::Angle, 60.0);
        if (mesh.indices.empty() || mesh.indices.size() % 3) __builtin_trap();
        for (uint32_t i : mesh.indices)
            if (i >= mesh.positions.size()) __builtin_trap();
        for (const auto& n : mesh.normals)
            if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) __builtin_trap();
    } catch (const shadelab::InputError& e) {
        const std::string message = e.what();
        if (message.rfind("fuzz.obj", 0) != 0 || message.find('\n') != std::string::npos) __builtin_trap();
    }
    return 0;
}
