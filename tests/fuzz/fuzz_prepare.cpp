// Any bytes as a scene, and an OBJ file it may name, through to prepared meshes: the normals and
// their creases, the OBJ reader's ear clipping, automatic tessellation, and a mesh file's level of
// detail ("detail" as a share, or "auto" within max_error_px, simplified here or taken from a chain of
// levels built from the file, as render and compare take it). Past the readers is where NaN
// normals and huge allocations come from, so the scene is held to small limits and every prepared
// mesh is checked: an InputError naming the file, or meshes within the limits, with finite positions
// and unit normals, and triangles that index them.
//
// The input is the scene's JSON, then optionally a line "#obj" and the OBJ text: every mesh "file"
// of the scene reads that text (written to a private folder), whatever path it names, so that no
// other file on the machine is read.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "mesh/lod.h"
#include "mesh/obj.h"
#include "render/auto_tessellation.h"
#include "render/prepare.h"
#include "scene/scene_json.h"
#include "util/error.h"

namespace {

// Small limits, so that a run covers many scenes: 2^16 vertices in all (the program's is 2^25), and a
// chain of three levels (the program's has seven).
constexpr double kMaxVertices = 1 << 16;
const std::vector<double> kChainShares = {1.0, 0.5, 0.25};

// A private folder for the OBJ text, removed when the fuzzer exits.
const std::filesystem::path& folder() {
    static const std::filesystem::path dir = [] {
        std::string t = (std::filesystem::temp_directory_path() / "fuzz-prepare-XXXXXX").string();
        if (!::mkdtemp(t.data())) __builtin_trap();
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(folder(), ec);
        });
        return std::filesystem::path(t);
    }();
    return dir;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    const size_t split = input.find("\n#obj\n");
    const std::string scene_text = input.substr(0, split);
    const std::filesystem::path obj = folder() / "mesh.obj";
    {
        std::ofstream out(obj, std::ios::binary | std::ios::trunc);
        if (split != std::string::npos) out << input.substr(split + 6);
    }
    try {
        shadelab::Scene scene = shadelab::parse_scene(scene_text, "fuzz.json", folder());
        for (shadelab::Object& o : scene.objects)
            if (o.mesh.primitive == shadelab::Primitive::File) o.mesh.file = obj;
        // "tessellation": "auto" picks its level for a variant and an image size: the scene's variant,
        // at a size taken from the input's length so that both small and large caps are reached.
        const int side = 16 << (size % 6);
        scene = shadelab::resolve_auto_tessellation(scene, scene.shading, side, side);
        // Level of detail: "auto" chooses for the same image height. Every other input length also gives
        // each mesh file a chain built from the OBJ, as render's second preparation and compare have.
        shadelab::PrepareOptions options;
        options.source = "fuzz.json";
        options.max_vertices = kMaxVertices;
        options.view_height = side;
        if (size % 2) {
            std::shared_ptr<const shadelab::LodChain> chain;
            for (const shadelab::Object& o : scene.objects) {
                if (o.mesh.primitive == shadelab::Primitive::File && !chain) {
                    try {
                        chain = std::make_shared<const shadelab::LodChain>(shadelab::build_lod_chain(shadelab::load_obj(obj), kChainShares));
                    } catch (const shadelab::InputError&) {
                        break;  // prepare_scene reports the file below, through the scene
                    }
                    if (chain->levels.empty() || chain->levels.size() > kChainShares.size() || chain->levels[0].share != 1.0) __builtin_trap();
                }
                options.chains.push_back(o.mesh.primitive == shadelab::Primitive::File ? chain : nullptr);
            }
        }
        const shadelab::PreparedScene prepared = shadelab::prepare_scene(scene, options);
        double vertices = 0;
        for (size_t k = 0; k < prepared.objects.size(); ++k) {
            const shadelab::PreparedObject& p = prepared.objects[k];
            const shadelab::Mesh& m = p.mesh;
            // The level drawn is what its choice says: a share in (0, 1], the triangles drawn, no more
            // than the file's, and errors that are never NaN, none at the mesh as authored. Its error in
            // pixels is infinite only for a simplified level seen from inside its bounding sphere (a
            // fixed share: "auto" draws the mesh in full there), where no projection bounds it.
            if (scene.objects[k].mesh.primitive == shadelab::Primitive::File) {
                const shadelab::DetailChoice& d = p.detail;
                if (!(d.share > 0 && d.share <= 1) || d.triangles != m.triangle_count() || d.triangles > d.authored_triangles) __builtin_trap();
                if (!(std::isfinite(d.error) && d.error >= 0 && d.error_px >= 0)) __builtin_trap();
                if (std::isinf(d.error_px) && (scene.objects[k].mesh.auto_detail || d.share == 1)) __builtin_trap();
                if (d.share == 1 && (d.error != 0 || d.triangles != d.authored_triangles)) __builtin_trap();
                if (!scene.objects[k].mesh.auto_detail && scene.objects[k].mesh.detail >= 1 && d.share != 1) __builtin_trap();
            }
            vertices += double(m.positions.size());
            if (m.indices.empty() || m.indices.size() % 3 || m.normals.size() != m.positions.size()) __builtin_trap();
            for (uint32_t i : m.indices)
                if (i >= m.positions.size()) __builtin_trap();
            for (const glm::vec3& v : m.positions)
                if (!finite(v)) __builtin_trap();
            // Unit normals, or the zero vector nowhere: compute_vertex_normals falls back to a face's
            // or (0,0,1), and a file's own normals are normalised on reading.
            for (const glm::vec3& n : m.normals)
                if (!finite(n) || std::abs(glm::length(n) - 1.0f) > 1e-3f) __builtin_trap();
        }
        if (vertices > kMaxVertices) __builtin_trap();
    } catch (const shadelab::InputError& e) {
        // One line that names the file: the scene's, or the OBJ's through the scene's.
        const std::string message = e.what();
        if (message.find('\n') != std::string::npos) __builtin_trap();
        if (message.rfind("fuzz.json", 0) != 0) __builtin_trap();
    }
    return 0;
}
