// The lighting probe's CPU side: the model with each term kept, and a pixel explained by the oracle.
#include <cmath>

#include <gtest/gtest.h>

#include "render/prepare.h"
#include "scene/scene_json.h"
#include "shading/oracle.h"
#include "shading/probe.h"

namespace shadelab {
namespace {

void expect_near(const glm::dvec3& got, const glm::dvec3& want, double eps = 1e-12) {
    EXPECT_NEAR(got.x, want.x, eps);
    EXPECT_NEAR(got.y, want.y, eps);
    EXPECT_NEAR(got.z, want.z, eps);
}

// The seed's example, term by term: ambient (0.5, 0.8, 0.2) under (1, 0, 0) is (0.5, 0, 0); a light
// along the normal gives N.L = 1, R = N, and V on R sees a specular power of 1.
TEST(Probe, EachTermOfTheSeedsExample) {
    Material m;
    m.ambient = {0.5, 0.8, 0.2};
    m.diffuse = {0.5, 0.8, 0.2};
    m.specular = {1, 1, 1};
    m.shininess = 10;
    const std::vector<ShadeLight> lights{{glm::dvec4(0, 0, 5, 1), {1, 0, 0}, {1, 0, 0}, {0.25, 0.25, 0.25}}};
    const Evaluation e = evaluate({0, 0, 0}, {0, 0, 2}, {0, 0, 3}, lights, m, false);
    ASSERT_EQ(e.lights.size(), 1u);
    const TermsOfLight& t = e.lights[0];
    expect_near(e.N, {0, 0, 1});
    expect_near(e.V, {0, 0, 1});
    expect_near(t.L, {0, 0, 1});
    expect_near(t.R, {0, 0, 1});
    EXPECT_NEAR(t.NdotL, 1.0, 1e-15);
    EXPECT_NEAR(t.VdotR, 1.0, 1e-15);
    EXPECT_NEAR(t.power, 1.0, 1e-15);
    expect_near(t.ambient, {0.5, 0, 0});
    expect_near(t.diffuse, {0.5, 0, 0});
    expect_near(t.specular, {0.25, 0.25, 0.25});
    expect_near(e.sum, {1.25, 0.25, 0.25});
}

// The light 60 degrees off the normal, the eye 30 degrees off it on the other side: R is 60 degrees
// the other way, so V.R = cos 30; H halves L and V, 15 degrees off N, so N.H = cos 15. A light behind
// (N.L < 0) keeps its ambient alone, whatever V.R.
TEST(Probe, CosinesAndTheLightBehind) {
    Material m;
    m.shininess = 4;
    const double a = M_PI / 3, v = M_PI / 6;
    const std::vector<ShadeLight> lights{{glm::dvec4(std::sin(a) * 5, 0, std::cos(a) * 5, 1), {0.1, 0.1, 0.1}, {1, 1, 1}, {1, 1, 1}},
                                         {glm::dvec4(0, 0, -5, 1), {0.2, 0.2, 0.2}, {1, 1, 1}, {1, 1, 1}}};
    const glm::dvec3 eye(-std::sin(v) * 4, 0, std::cos(v) * 4);
    const Evaluation phong = evaluate({0, 0, 0}, {0, 0, 1}, eye, lights, m, false);
    EXPECT_NEAR(phong.lights[0].NdotL, 0.5, 1e-12);
    EXPECT_NEAR(phong.lights[0].VdotR, std::cos(M_PI / 6), 1e-12);
    EXPECT_NEAR(phong.lights[0].NdotH, std::cos(M_PI / 12), 1e-12);
    EXPECT_NEAR(phong.lights[0].power, std::pow(std::cos(M_PI / 6), 4), 1e-12);
    const Evaluation blinn = evaluate({0, 0, 0}, {0, 0, 1}, eye, lights, m, true);
    EXPECT_NEAR(blinn.lights[0].power, std::pow(std::cos(M_PI / 12), 4), 1e-12);
    EXPECT_LT(phong.lights[1].NdotL, 0.0);
    expect_near(phong.lights[1].diffuse, {0, 0, 0});
    expect_near(phong.lights[1].specular, {0, 0, 0});
    expect_near(phong.lights[1].ambient, m.ambient * 0.2);
    // The kept terms are the sum illuminate() draws, to the last bit.
    for (bool b : {false, true}) {
        const Evaluation e = evaluate({0.1, 0.2, 0.3}, {0.3, 0.1, 0.9}, eye, lights, m, b);
        const glm::dvec3 I = illuminate({0.1, 0.2, 0.3}, {0.3, 0.1, 0.9}, eye, lights, m, b);
        EXPECT_EQ(e.sum.x, I.x);
        EXPECT_EQ(e.sum.y, I.y);
        EXPECT_EQ(e.sum.z, I.z);
    }
}

// A pixel of the default scene in each variant: the account adds up to the oracle's colour,
// flat's centroid is its triangle's corners' mean, and Gouraud's weights make its sum.
TEST(Probe, APixelExplainedInEachVariant) {
    const PreparedScene scene = prepare_scene(default_scene());
    const int w = 64, h = 64;
    const glm::dmat4 vp = view_projection(scene.scene, w, h);
    const Visibility vis = oracle_visibility(scene, w, h, 0.01);
    const glm::uvec2 id = vis.ids[size_t(30) * w + 36];
    ASSERT_NE(id.x, 0u);
    for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::BlinnPhong}) {
        const PixelProbe p = probe_pixel(scene, s, SHADELAB_TERM_ALL, vp, w, h, 36, 30, id.x - 1, id.y);
        expect_near(p.value, oracle_color(scene, s, SHADELAB_TERM_ALL, vp, w, h, 36, 30, id.x - 1, id.y), 0.0);
        expect_near(p.value, glm::clamp(p.sum, 0.0, 1.0), 0.0);
        EXPECT_NEAR(p.bary.x + p.bary.y + p.bary.z, 1.0, 1e-12);
        if (s == Shading::Flat) {
            ASSERT_EQ(p.evaluations.size(), 1u);
            expect_near(p.centroid, (p.corners[0] + p.corners[1] + p.corners[2]) / 3.0, 1e-12);
            expect_near(p.evaluations[0].P, p.centroid);
        } else if (s == Shading::Gouraud) {
            ASSERT_EQ(p.evaluations.size(), 3u);
            glm::dvec3 sum(0.0);
            for (int i = 0; i < 3; ++i) {
                expect_near(p.evaluations[size_t(i)].P, p.corners[size_t(i)]);
                sum += p.bary[i] * p.evaluations[size_t(i)].sum;
            }
            expect_near(p.sum, sum);
        } else {
            ASSERT_EQ(p.evaluations.size(), 1u);
            expect_near(p.evaluations[0].P, p.bary.x * p.corners[0] + p.bary.y * p.corners[1] + p.bary.z * p.corners[2]);
            // Interpolated unit normals are shorter than unit inside the triangle.
            EXPECT_LE(glm::length(p.interpolated_normal), 1.0 + 1e-12);
            expect_near(p.evaluations[0].N, glm::normalize(p.interpolated_normal));
        }
    }
}

} // namespace
} // namespace shadelab
