// Rendering with primitive IDs and checking every pixel against the CPU oracle: coverage against an
// independent pixel-centre rasteriser, colour within a stated tolerance, the background exactly.
#pragma once
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "gpu_test_env.h"
#include "render/renderer.h"

namespace shadelab {
// Variant names in test output, rather than gtest's byte dump.
inline void PrintTo(Shading s, std::ostream* os) { *os << to_string(s); }
} // namespace shadelab

namespace shadelab::test {

inline constexpr Shading kAllShadings[] = {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::BlinnPhong};
inline constexpr int kWidth = 160;  // not square, so that an aspect-ratio mistake shows
inline constexpr int kHeight = 120;
inline constexpr double kTolerance = 2.0 / 255.0;
// lavapipe snaps vertices to 1/256 pixel: a centre this close to an edge may fall either way.
inline constexpr double kEdgeMarginPx = 1.0 / 64.0;
// A point where a light's N.L is within this of 0 is on its terminator: the shader's float N.L may fall
// on either side of 0 there (1e-6 is some 16 roundings of 2^-24, of its cosine and of the interpolated
// normal), and the diffuse and specular terms are drawn or not with it. Where the specular term is
// large (V.R > 0: a back-lit rim, a light in the plane), a pixel that fails the oracle as it is may
// match it with that light on the other side (illuminate's `terminator`): the lights within this of
// 0 are flipped, and no others, and the pixel must then be within the tolerance.
inline constexpr double kTerminator = 1e-6;

struct OracleCase {
    const char* name;
    const char* json;
};

// The oracle scenes, each drawn in all four variants by the readback tests (and measured by the
// metrics pass's). The shininesses are whole numbers, which the shader raises by repeated squaring,
// except the torus's, which takes GLSL's pow.
inline constexpr OracleCase kOracleScenes[] = {
    {"sphere", R"({"camera": {"eye": [0.3, 0.4, 3]}})"},
    {"cube", R"({"camera": {"eye": [2.5, 2, 3.5]}, "objects": [{"mesh": {"primitive": "cube"}, "rotate": [10, 20, 0],
        "material": {"shininess": 20}}]})"},
    {"torus", R"({"camera": {"eye": [0, 2, 3]}, "lights": [{"position": [1, 3, 2]}],
        "objects": [{"mesh": {"primitive": "torus", "segments": 40, "rings": 20}, "rotate": [20, 0, 0],
        "material": {"shininess": 37.5}}]})"},
    {"ellipsoid", R"({"camera": {"eye": [0, 0, 5]}, "objects": [{"mesh": {"primitive": "sphere", "segments": 48, "rings": 24},
        "scale": [2, 1, 0.5], "rotate": [30, 40, 10], "material": {"shininess": 80}}]})"},
    {"two_lights", R"({"lights": [{"type": "point", "position": [2, 2, 2], "ambient": [0.05, 0.05, 0.05]},
        {"type": "directional", "direction": [1, -0.5, -1], "ambient": [0.05, 0, 0], "diffuse": [0.3, 0.4, 0.5], "specular": [0.5, 0.5, 0.5]}],
        "objects": [{"mesh": {"primitive": "icosphere", "subdivisions": 2}, "material": {"shininess": 33}}]})"},
    {"shiny256", R"({"objects": [{"mesh": {"primitive": "sphere", "segments": 40, "rings": 20},
        "material": {"shininess": 256}}]})"},
    {"mirrored", R"({"camera": {"eye": [1, 1, 3]}, "objects": [{"mesh": {"primitive": "torus"}, "scale": [-1, 1, 1],
        "rotate": [50, 0, 0]}]})"},
    {"plane_and_sphere", R"({"camera": {"eye": [0, 2.5, 3.5]}, "lights": [{"position": [0.5, 2, 0.5]}],
        "objects": [{"mesh": {"primitive": "plane", "subdivisions": 4}, "scale": 2, "translate": [0, -1, 0]},
                    {"mesh": {"primitive": "sphere"}, "scale": 0.6, "material": {"diffuse": [0.2, 0.4, 1]}}]})"},
    {"obj_no_normals", R"({"camera": {"eye": [1.5, 1.2, 2.5]}, "objects": [{"mesh": {"file": "icosahedron.obj"}}]})"},
    // A light behind and beside the sphere: the visible rim on the far side from it has N.L < 0 and
    // V.R > 0, where specular drawn without its N.L > 0 test would show; and the lit crescent's edge is
    // a terminator where the specular term jumps (tests/oracle_check.cpp's exemption).
    {"backlit_rim", R"({"lights": [{"position": [2.5, 1, -2.5], "ambient": [0.05, 0.05, 0.05]}],
        "objects": [{"mesh": {"primitive": "sphere", "segments": 48, "rings": 24}, "material": {"shininess": 8}}]})"},
    // A directional light that travels in the plane: every pixel is on the terminator (N.L is 0 up to
    // rounding, of either sign), seen from where V.R > 0, so the specular term is all or nothing there.
    {"light_in_plane", R"({"camera": {"eye": [2, 2, 3]}, "lights": [{"type": "directional", "direction": [0.8660254037844386, 0.5, 0],
        "ambient": [0.1, 0.1, 0.1]}], "objects": [{"mesh": {"primitive": "plane", "subdivisions": 4}, "rotate": [0, 0, 30], "scale": 1.5,
        "material": {"shininess": 8}}]})"},
};

// Names in test output, rather than gtest's byte dump of the struct.
inline void PrintTo(const OracleCase& c, std::ostream* os) { *os << c.name; }

// A scene from JSON text; relative mesh paths resolve against tests/data.
Scene scene_from(const std::string& json);

// Options for one variant at kWidth x kHeight, the rest as RenderOptions has it.
RenderOptions options_for(Shading shading);
// One frame with `options`, read back.
Readback render(const PreparedScene& scene, const RenderOptions& options);
// One frame at w x h with the ID attachment, read back.
Readback render(const PreparedScene& scene, Shading shading, uint32_t terms = SHADELAB_TERM_ALL, int w = kWidth,
                int h = kHeight, VkFormat color_format = kColorFormat);

// Difference heat map: red saturates at 0.05, green at 0.5.
ImageF heat_map(const ImageF& a, const ImageF& b);

// Renders at kWidth x kHeight and checks every pixel with EXPECT_*; on failure writes NAME-rendered,
// NAME-oracle and NAME-diff PNGs. Returns the number of covered pixels.
size_t expect_matches_oracle(const std::string& name, const PreparedScene& scene, Shading shading,
                             double tolerance = kTolerance, size_t min_covered = kWidth * kHeight / 50);

} // namespace shadelab::test
