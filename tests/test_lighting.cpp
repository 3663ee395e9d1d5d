// The CPU oracle's illumination model against hand-computed values, and the transforms it relies on.
#include <cmath>

#include <gtest/gtest.h>

#include "render/prepare.h"
#include "shading/lighting.h"

namespace shadelab {
namespace {

constexpr double kEps = 1e-12;

void expect_near(const glm::dvec3& got, const glm::dvec3& want, double eps = kEps) {
    EXPECT_NEAR(got.x, want.x, eps);
    EXPECT_NEAR(got.y, want.y, eps);
    EXPECT_NEAR(got.z, want.z, eps);
}

ShadeLight point_light(glm::dvec3 position, glm::dvec3 la, glm::dvec3 ld, glm::dvec3 ls) {
    return {glm::dvec4(position, 1.0), la, ld, ls};
}

Material material(glm::dvec3 ma, glm::dvec3 md, glm::dvec3 ms, double n) {
    Material m;
    m.ambient = ma;
    m.diffuse = md;
    m.specular = ms;
    m.shininess = n;
    return m;
}

const glm::dvec3 kOrigin(0.0), kUp(0, 0, 1);

TEST(Lighting, SeedWorkedExample) {
    // Material (0.5, 0.8, 0.2) under light (1,1,1) shows (0.5, 0.8, 0.2); under (1,0,0), (0.5, 0, 0).
    const Material m = material({0.5, 0.8, 0.2}, {0, 0, 0}, {0, 0, 0}, 10);
    const glm::dvec3 eye(0, 0, 5);
    expect_near(illuminate(kOrigin, kUp, eye, {point_light({0, 0, 5}, {1, 1, 1}, {0, 0, 0}, {0, 0, 0})}, m, false), {0.5, 0.8, 0.2});
    expect_near(illuminate(kOrigin, kUp, eye, {point_light({0, 0, 5}, {1, 0, 0}, {0, 0, 0}, {0, 0, 0})}, m, false), {0.5, 0, 0});
}

TEST(Lighting, DiffuseIsLambertian) {
    const Material m = material({0, 0, 0}, {0.5, 1, 0.25}, {0, 0, 0}, 10);
    // Light at 60 degrees from the normal: N.L = 0.5.
    const glm::dvec3 light(std::sin(M_PI / 3), 0, std::cos(M_PI / 3));
    expect_near(illuminate(kOrigin, kUp, {0, 0, 3}, {point_light(light * 7.0, {0, 0, 0}, {1, 1, 1}, {0, 0, 0})}, m, false),
                {0.25, 0.5, 0.125});
}

TEST(Lighting, SpecularFollowsTheReflection) {
    const Material m = material({0, 0, 0}, {0, 0, 0}, {1, 1, 1}, 8);
    // Light at 30 degrees on one side; R is at 30 degrees on the other. An eye on R sees 1,
    // an eye 20 degrees off R sees cos(20deg)^8.
    const double a = M_PI / 6;
    const std::vector<ShadeLight> lights{point_light(glm::dvec3(std::sin(a), 0, std::cos(a)) * 4.0, {0, 0, 0}, {0, 0, 0}, {1, 1, 1})};
    const glm::dvec3 on_r(-std::sin(a), 0, std::cos(a));
    expect_near(illuminate(kOrigin, kUp, on_r * 3.0, lights, m, false), glm::dvec3(1.0));
    const double off = a + M_PI / 9;
    const glm::dvec3 off_r(-std::sin(off), 0, std::cos(off));
    expect_near(illuminate(kOrigin, kUp, off_r * 3.0, lights, m, false), glm::dvec3(std::pow(std::cos(M_PI / 9), 8)));
}

TEST(Lighting, NoSpecularOrDiffuseWhenTheLightIsBehind) {
    const Material m = material({0.1, 0.1, 0.1}, {1, 1, 1}, {1, 1, 1}, 1);
    // The light below the surface; the eye where a mirrored reflection would be bright.
    const std::vector<ShadeLight> lights{point_light({0.3, 0, -1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1})};
    expect_near(illuminate(kOrigin, kUp, {-0.3, 0, -1}, lights, m, false), glm::dvec3(0.1));
    expect_near(illuminate(kOrigin, kUp, {-0.3, 0, -1}, lights, m, true), glm::dvec3(0.1));
    // Grazing: N.L exactly 0.
    const std::vector<ShadeLight> grazing{point_light({1, 0, 0}, {0, 0, 0}, {1, 1, 1}, {1, 1, 1})};
    expect_near(illuminate(kOrigin, kUp, {-1, 0, 0.001}, grazing, m, false), glm::dvec3(0.0));
}

TEST(Lighting, SpecularPowerIsGuarded) {
    EXPECT_EQ(specular_power(0.0, 1.0), 0.0);
    EXPECT_EQ(specular_power(-0.5, 3.0), 0.0);
    EXPECT_EQ(specular_power(-0.5, 0.5), 0.0);  // pow would be NaN
    EXPECT_DOUBLE_EQ(specular_power(0.25, 0.5), 0.5);
}

TEST(Lighting, BlinnPhongUsesTheHalfVector) {
    const Material m = material({0, 0, 0}, {0, 0, 0}, {1, 1, 1}, 16);
    // L and V symmetric about N: H = N, so N.H = 1; Phong gives the same here (V = R).
    const std::vector<ShadeLight> lights{point_light({1, 0, 1}, {0, 0, 0}, {0, 0, 0}, {1, 1, 1})};
    expect_near(illuminate(kOrigin, kUp, {-1, 0, 1}, lights, m, true), glm::dvec3(1.0));
    // Eye straight above, light at 45 degrees: H is at 22.5 degrees, N.H = cos(22.5deg);
    // Phong's V.R = cos(45deg).
    expect_near(illuminate(kOrigin, kUp, {0, 0, 2}, lights, m, true), glm::dvec3(std::pow(std::cos(M_PI / 8), 16)));
    expect_near(illuminate(kOrigin, kUp, {0, 0, 2}, lights, m, false), glm::dvec3(std::pow(std::cos(M_PI / 4), 16)));
}

TEST(Lighting, TheNormalsLengthDoesNotMatter) {
    // The variants pass N as the rasteriser interpolated it (shorter than unit) or as the normal
    // matrix scaled it: the light at 45 degrees gives N.L = cos(45deg) whatever N's length.
    const Material m = material({0, 0, 0}, {0.5, 0.5, 0.5}, {1, 1, 1}, 16);
    const std::vector<ShadeLight> lights{point_light({1, 0, 1}, {0, 0, 0}, {1, 1, 1}, {1, 1, 1})};
    for (const double length : {0.25, 1.0, 3.0}) {
        const glm::dvec3 N = length * kUp;
        expect_near(illuminate(kOrigin, N, {0, 0, 2}, lights, m, false),
                    glm::dvec3(0.5 * std::cos(M_PI / 4) + std::pow(std::cos(M_PI / 4), 16)));
        expect_near(illuminate(kOrigin, N, {0, 0, 2}, lights, m, true),
                    glm::dvec3(0.5 * std::cos(M_PI / 4) + std::pow(std::cos(M_PI / 8), 16)));
    }
}

TEST(Lighting, DirectionalLightShinesAlongItsDirection) {
    Light l;
    l.type = LightType::Directional;
    l.direction = {0, 0, -2};  // travelling down -Z onto a surface facing +Z: L = +Z
    const ShadeLight s = shade_light(l);
    // -direction wherever P is; illuminate() normalises it.
    expect_near(light_vector(s, {5, 5, 5}), {0, 0, 2});
    expect_near(light_vector(s, {-1, 0, 7}), {0, 0, 2});
}

TEST(Lighting, LightsSumAndTermsSelect) {
    const Material m = material({0.2, 0.2, 0.2}, {0.5, 0.5, 0.5}, {1, 1, 1}, 1);
    const std::vector<ShadeLight> lights{point_light({0, 0, 1}, {0.5, 0.5, 0.5}, {1, 1, 1}, {0, 0, 0}),
                                         point_light({0, 0, 2}, {0.5, 0.5, 0.5}, {0, 0, 0}, {0, 0, 0})};
    expect_near(illuminate(kOrigin, kUp, {0, 0, 3}, lights, m, false), glm::dvec3(0.2 + 0.5));
    expect_near(illuminate(kOrigin, kUp, {0, 0, 3}, lights, m, false, SHADELAB_TERM_AMBIENT), glm::dvec3(0.2));
    expect_near(illuminate(kOrigin, kUp, {0, 0, 3}, lights, m, false, SHADELAB_TERM_DIFFUSE), glm::dvec3(0.5));
}

TEST(Lighting, ZeroVectorsStayFinite) {
    EXPECT_EQ(safe_normalize(glm::dvec3(0.0)), glm::dvec3(0.0));
    // A light at the surface point itself: L = 0, only ambient.
    const Material m = material({0.3, 0.3, 0.3}, {1, 1, 1}, {1, 1, 1}, 0.5);
    expect_near(illuminate(kOrigin, kUp, {0, 0, 1}, {point_light(kOrigin, {1, 1, 1}, {1, 1, 1}, {1, 1, 1})}, m, false), glm::dvec3(0.3));
}

TEST(Transforms, NormalMatrixKeepsNormalsPerpendicular) {
    Object o;
    o.scale = {2, 1, 1};
    const glm::dmat4 M = model_matrix(o);
    const glm::dvec3 N = glm::normalize(glm::dvec3(1, 1, 0)), T = glm::normalize(glm::dvec3(1, -1, 0));
    const glm::dvec3 t = glm::dmat3(M) * T;
    EXPECT_NEAR(glm::dot(glm::normalize(normal_matrix(M) * N), glm::normalize(t)), 0.0, 1e-15);
    // The naive mat3(M) is wrong by exactly 0.6 here.
    EXPECT_NEAR(glm::dot(glm::normalize(glm::dmat3(M) * N), glm::normalize(t)), 0.6, 1e-15);
}

TEST(Transforms, RotationOrderIsXThenYThenZ) {
    Object o;
    o.rotate = {90, 90, 0};
    // +Y -> (X by 90) +Z -> (Y by 90) +X.
    expect_near(glm::dvec3(model_matrix(o) * glm::dvec4(0, 1, 0, 1)), {1, 0, 0}, 1e-15);
    o.rotate = {0, 90, 90};
    // +X -> (Y by 90) -Z -> (Z by 90) -Z.
    expect_near(glm::dvec3(model_matrix(o) * glm::dvec4(1, 0, 0, 1)), {0, 0, -1}, 1e-15);
    o.rotate = {0, 0, 0};
    o.translate = {1, 2, 3};
    o.scale = {2, 2, 2};
    expect_near(glm::dvec3(model_matrix(o) * glm::dvec4(1, 1, 1, 1)), {3, 4, 5}, 1e-15);  // scale before translate
}

TEST(Transforms, MirroringKeepsNormalsOutward) {
    Object o;
    o.scale = {-1, 1, 1};
    const glm::dmat4 M = model_matrix(o);
    // The point (1,0,0) of a unit sphere goes to (-1,0,0); its outward normal must follow.
    expect_near(glm::normalize(normal_matrix(M) * glm::dvec3(1, 0, 0)), {-1, 0, 0});
}

TEST(Transforms, ProjectionPutsWorldUpAtTheTopOfTheImage) {
    Camera c;
    const glm::dmat4 vp = projection_matrix(c, 4.0 / 3.0) * view_matrix(c);
    const glm::dvec4 centre = vp * glm::dvec4(0, 0, 0, 1);
    EXPECT_NEAR(centre.x / centre.w, 0.0, 1e-15);
    EXPECT_NEAR(centre.y / centre.w, 0.0, 1e-15);
    const glm::dvec4 up = vp * glm::dvec4(0, 1, 0, 1);
    EXPECT_LT(up.y / up.w, 0.0);  // Vulkan NDC: y = -1 is row 0, the top
    const glm::dvec4 right = vp * glm::dvec4(1, 0, 0, 1);
    EXPECT_GT(right.x / right.w, 0.0);
    // Depth runs 0..1 from near to far.
    const glm::dvec4 near_pt = vp * glm::dvec4(0, 0, c.eye.z - c.near, 1);
    const glm::dvec4 far_pt = vp * glm::dvec4(0, 0, c.eye.z - c.far, 1);
    EXPECT_NEAR(near_pt.z / near_pt.w, 0.0, 1e-12);
    EXPECT_NEAR(far_pt.z / far_pt.w, 1.0, 1e-12);
    // Vertical field of view: a point at the top edge of the frustum lands on y = -1.
    const double half = std::tan(glm::radians(c.fov_y) / 2) * c.eye.z;
    const glm::dvec4 top = vp * glm::dvec4(0, half, 0, 1);
    EXPECT_NEAR(top.y / top.w, -1.0, 1e-12);
}

} // namespace
} // namespace shadelab
