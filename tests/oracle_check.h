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
