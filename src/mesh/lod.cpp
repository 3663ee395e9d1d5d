#include "mesh/lod.h"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <atomic>
#include <thread>
#include <unordered_map>

#include <glm/gtc/constants.hpp>

#include <meshoptimizer.h>

namespace shadelab {
namespace {

// A level within this factor of its target triangle count has reached it.
constexpr double kReachedFactor = 1.5;

size_t target_triangles(size_t authored, double share) {
    return size_t(std::max(1.0, std::round(double(authored) * share)));
}

// The authored vertices that `indices` use, renumbered in their first use's order.
Mesh compact(const Mesh& authored, const std::vector<uint32_t>& indices) {
    Mesh out;
    std::vector<uint32_t> remap(authored.positions.size(), UINT32_MAX);
    out.indices.reserve(indices.size());
    const bool normals = authored.normals.size() == authored.positions.size();
    for (uint32_t v : indices) {
        if (remap[v] == UINT32_MAX) {
            remap[v] = uint32_t(out.positions.size());
            out.positions.push_back(authored.positions[v]);
            if (normals) out.normals.push_back(authored.normals[v]);
        }
        out.indices.push_back(remap[v]);
    }
    return out;
}

double angle_at(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r) {
    return std::acos(std::clamp(glm::dot(glm::normalize(q - p), glm::normalize(r - p)), -1.0, 1.0));
}

glm::dvec3 unit_normal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    return len > 0 ? n / len : glm::dvec3(0.0);
}

// Caps: triangles with a corner near 180 degrees, whose third vertex lies close to the opposite edge.
// The simplifier leaves them where collapses meet; on a curved surface that vertex sits off the edge
// along the surface normal, so a cap's plane stands across the surface, and its corner's weight (up to
// pi) drags the averaged normals of its vertices sideways: dark specks under angle-weighted normals.
// Each cap's long edge is flipped to its neighbour's far vertex where the two triangles that result lie
// within 20 degrees of the neighbour's plane (so the surface moves by at most the cap's own height),
// the pair was not Delaunay (opposite angles summing past 180 degrees) and the new edge is not already
// there. Returns the flips made.
size_t flip_caps(Mesh& mesh) {
    const double kCapAngle = glm::radians(150.0), kPlaneCos = std::cos(glm::radians(20.0));
    const auto at = [&](uint32_t v) { return glm::dvec3(mesh.positions[v]); };
    const auto key = [](uint32_t a, uint32_t b) { return uint64_t(a) << 32 | b; };
    const size_t triangles = mesh.triangle_count();
    size_t flips = 0;
    for (int pass = 0; pass < 8; ++pass) {
        std::unordered_map<uint64_t, uint32_t> edges;  // directed edge -> its triangle
        edges.reserve(3 * triangles);
        for (uint32_t t = 0; t < triangles; ++t)
            for (int i = 0; i < 3; ++i) edges[key(mesh.indices[3 * t + i], mesh.indices[3 * t + (i + 1) % 3])] = t;
        std::vector<char> flipped(triangles, 0);
        const size_t before = flips;
        for (uint32_t t = 0; t < triangles; ++t) {
            for (int i = 0; i < 3 && !flipped[t]; ++i) {
                uint32_t* v = &mesh.indices[3 * t];
                const uint32_t p0 = v[i], p1 = v[(i + 1) % 3], p2 = v[(i + 2) % 3];  // the cap's corner is p1
                const double corner = angle_at(at(p1), at(p0), at(p2));
                if (corner < kCapAngle) continue;
                const auto across = edges.find(key(p0, p2));
                if (across == edges.end() || flipped[across->second]) continue;
                uint32_t* w = &mesh.indices[3 * across->second];
                const uint32_t x = w[0] != p0 && w[0] != p2 ? w[0] : w[1] != p0 && w[1] != p2 ? w[1] : w[2];
                if (x == p1 || corner + angle_at(at(x), at(p0), at(p2)) <= glm::pi<double>()) continue;
                if (edges.count(key(p1, x)) || edges.count(key(x, p1))) continue;
                const glm::dvec3 plane = unit_normal(at(p0), at(p2), at(x));
                if (glm::dot(unit_normal(at(p0), at(p1), at(x)), plane) < kPlaneCos ||
                    glm::dot(unit_normal(at(p1), at(p2), at(x)), plane) < kPlaneCos)
                    continue;
                flipped[t] = flipped[across->second] = 1;
                v[0] = p0, v[1] = p1, v[2] = x;
                w[0] = p1, w[1] = p2, w[2] = x;
                ++flips;
            }
        }
        if (flips == before) break;
    }
    return flips;
}

} // namespace

std::vector<double> default_detail_shares() { return {1.0, 1.0 / 2, 1.0 / 4, 1.0 / 8, 1.0 / 16, 1.0 / 32, 1.0 / 64}; }

bool reached(const LodLevel& level, size_t authored_triangles) {
    return double(level.mesh.triangle_count()) <= kReachedFactor * double(target_triangles(authored_triangles, level.share));
}

LodLevel simplify_to(const Mesh& authored, double share) {
    LodLevel level;
    level.share = share;
    if (share >= 1.0 || authored.indices.empty()) {
        level.share = 1.0;
        level.mesh = authored;
        return level;
    }
    const float* positions = &authored.positions[0].x;
    const size_t vertices = authored.positions.size(), stride = sizeof(glm::vec3);
    const size_t target = 3 * target_triangles(authored.triangle_count(), share);
    const double scale = meshopt_simplifyScale(positions, vertices, stride);
    std::vector<uint32_t> indices(authored.indices.size());
    float error = 0;
    // No bound on the error: the level is asked for by its triangle count, and reports what that cost.
    indices.resize(meshopt_simplify(indices.data(), authored.indices.data(), authored.indices.size(), positions, vertices, stride, target,
                                    FLT_MAX, 0, &error));
    level.mesh = compact(authored, indices);
    level.error = double(error) * scale;
    if (reached(level, authored.triangle_count())) {
        flip_caps(level.mesh);
        return level;
    }
    // Seams and non-manifold edges can stop the topology-preserving simplifier early; the sloppy one
    // clusters vertices on a grid instead, and reports its error too.
    std::vector<uint32_t> sloppy(authored.indices.size());
    float sloppy_error = 0;
    sloppy.resize(meshopt_simplifySloppy(sloppy.data(), authored.indices.data(), authored.indices.size(), positions, vertices, stride,
                                         target, FLT_MAX, &sloppy_error));
    if (!sloppy.empty() && sloppy.size() < indices.size()) {
        level.mesh = compact(authored, sloppy);
        level.error = double(sloppy_error) * scale;
        level.sloppy = true;
    }
    flip_caps(level.mesh);
    return level;
}

LodChain build_lod_chain(const Mesh& authored, const std::vector<double>& shares) {
    LodChain chain;
    const size_t triangles = authored.triangle_count();
    size_t count = 0;
    while (count < shares.size() && !(shares[count] < 1.0 && double(triangles) * shares[count] < kFewestLevelTriangles)) ++count;
    // Each level depends on the authored mesh alone, so they are made side by side, a thread a core.
    std::vector<LodLevel> made(count);
    std::atomic<size_t> next{0};
    const auto work = [&] {
        for (size_t i; (i = next++) < count;) made[i] = simplify_to(authored, shares[i]);
    };
    std::vector<std::thread> threads(std::min<size_t>(count, std::max(1u, std::thread::hardware_concurrency())) - (count ? 1 : 0));
    for (std::thread& t : threads) t = std::thread(work);
    work();
    for (std::thread& t : threads) t.join();
    for (LodLevel& level : made) {
        if (!chain.levels.empty() && level.mesh.triangle_count() >= chain.levels.back().mesh.triangle_count()) {
            chain.stall = "the simplifier stops at " + std::to_string(chain.levels.back().mesh.triangle_count()) + " triangles (" +
                          share_text(chain.levels.back().share) + "): " + share_text(level.share) + " made no fewer";
            return chain;
        }
        chain.levels.push_back(std::move(level));
    }
    if (count < shares.size())
        chain.stall = share_text(shares[count]) + " of " + std::to_string(triangles) + " triangles would be fewer than " +
                      std::to_string(int(kFewestLevelTriangles));
    return chain;
}

std::string share_text(double share) {
    if (share >= 1.0) return "1";
    const double inverse = 1.0 / share;
    const double power = std::round(std::log2(inverse));
    if (std::abs(inverse - std::exp2(power)) < 1e-9 * inverse) return "1/" + std::to_string(static_cast<long long>(std::exp2(power)));
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", share);
    return text;
}

} // namespace shadelab
