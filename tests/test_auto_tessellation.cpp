// "tessellation": "auto": the scene reader's keys and the rule's shape (the GPU test in test_compare.cpp
// checks the error it yields against the analytic reference).
#include <gtest/gtest.h>

#include "render/auto_tessellation.h"
#include "scene/scene_json.h"
#include "util/error.h"

namespace shadelab {
namespace {

Scene parse(const std::string& json) { return parse_scene(json, "auto.json", "."); }

TEST(AutoTessellation, SceneReaderKeys) {
    const Scene s = parse(R"({"objects": [{"mesh": {"primitive": "torus", "tessellation": "auto", "target_error": 0.004}}]})");
    EXPECT_TRUE(s.objects[0].mesh.auto_tessellation);
    EXPECT_EQ(s.objects[0].mesh.target_error, 0.004);
    EXPECT_EQ(parse(R"({"objects": [{"mesh": {"primitive": "sphere", "tessellation": "auto"}}]})").objects[0].mesh.target_error, 0.01);
    EXPECT_FALSE(parse(R"({"objects": [{"mesh": {"primitive": "sphere"}}]})").objects[0].mesh.auto_tessellation);
}

TEST(AutoTessellation, SceneReaderErrors) {
    auto message = [](const std::string& json) {
        try {
            parse(json);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message(R"({"objects": [{"mesh": {"primitive": "sphere", "tessellation": "fine"}}]})"),
              "auto.json: objects[0].mesh.tessellation: must be \"auto\"");
    EXPECT_EQ(message(R"({"objects": [{"mesh": {"primitive": "sphere", "target_error": 0.1}}]})"),
              "auto.json: objects[0].mesh.target_error: needs \"tessellation\": \"auto\"");
    EXPECT_EQ(message(R"({"objects": [{"mesh": {"primitive": "sphere", "tessellation": "auto", "segments": 8}}]})"),
              "auto.json: objects[0].mesh.segments: not with \"tessellation\": \"auto\"");
    EXPECT_EQ(message(R"({"objects": [{"mesh": {"primitive": "sphere", "tessellation": "auto", "target_error": 0}}]})"),
              "auto.json: objects[0].mesh.target_error: must be > 0 and <= 1");
    EXPECT_NE(message(R"({"objects": [{"mesh": {"primitive": "cube", "tessellation": "auto"}}]})"), "no error");
}

TEST(AutoTessellation, FarIsCoarseCloseIsFine) {
    Scene s = parse(R"({"objects": [{"mesh": {"primitive": "sphere", "tessellation": "auto"}}]})");
    Object o = s.objects[0];
    const int close = auto_level(o, s.camera, Shading::Flat, 0.01, 512, 512);
    o.translate = {0, 0, -60};
    const int far = auto_level(o, s.camera, Shading::Flat, 0.01, 512, 512);
    EXPECT_LT(far, close);
    EXPECT_GE(far, 8);
    // The size bound: 2 pi r pixels.
    EXPECT_NEAR(far, 2 * 3.14159265 * projected_radius_px(o, s.camera, 512), 1.0);
}

TEST(AutoTessellation, BetterVariantsAndLooserTargetsNeedFewerSegments) {
    const Scene s = parse(R"({"objects": [{"mesh": {"primitive": "sphere", "tessellation": "auto"}}]})");
    const Object& o = s.objects[0];
    const int flat = auto_level(o, s.camera, Shading::Flat, 0.01, 1024, 1024);
    const int gouraud = auto_level(o, s.camera, Shading::Gouraud, 0.01, 1024, 1024);
    const int phong = auto_level(o, s.camera, Shading::Phong, 0.01, 1024, 1024);
    EXPECT_LT(phong, gouraud);
    EXPECT_LT(gouraud, flat);
    EXPECT_LT(auto_level(o, s.camera, Shading::Phong, 0.05, 1024, 1024), phong);
    EXPECT_EQ(phong, 41);  // ceil((1.25 * 5.295 / 0.01)^(1 / 1.752))
}

TEST(AutoTessellation, ResolveSetsTheCounts) {
    const Scene s = resolve_auto_tessellation(
        parse(R"({"objects": [{"mesh": {"primitive": "sphere", "tessellation": "auto"}},
                              {"mesh": {"primitive": "icosphere", "tessellation": "auto"}},
                              {"mesh": {"primitive": "sphere", "segments": 5}}]})"),
        Shading::Phong, 512, 512);
    EXPECT_EQ(s.objects[0].mesh.segments, 41);
    EXPECT_EQ(s.objects[0].mesh.rings, 20);
    EXPECT_EQ(s.objects[1].mesh.subdivisions, 3);  // 41 * 63.4 / 360 = 7.2: 2^3
    EXPECT_EQ(s.objects[2].mesh.segments, 5);
}

} // namespace
} // namespace shadelab
