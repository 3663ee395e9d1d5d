// Face and vertex normals. Everything is summed in double: a vertex of a fine mesh adds many nearly
// parallel unit vectors, and the normal must not depend on the order they come in by more than rounding.
#include "mesh/normals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <meshoptimizer.h>

namespace shadelab {
namespace {

// A triangle is degenerate when |cross| <= kDegenerate * (longest edge)^2, i.e. its height is below a
// millionth of its length. Positions are floats: three collinear points rounded to float land at about
// 1e-8 .. 1e-6 on this scale, and the "normal" of such a sliver is rounding noise pointing anywhere.
// Tessellations sit far above it: primitives at the scene reader's limit of 4096 segments stay above 1e-4
// (only a torus whose minor radius is within 0.1% of its major gets near 1e-6, at its inner equator).
constexpr double kDegenerate = 1e-6;

struct Face {
    glm::dvec3 normal{0};  // unit, or zero for a degenerate face
    bool usable = false;   // false: degenerate (or non-finite), so it adds nothing to any vertex
};

Face make_face(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2) {
    const glm::dvec3 e01 = p1 - p0, e02 = p2 - p0, e12 = p2 - p1;
    const glm::dvec3 cross = glm::cross(e01, e02);
    const double longest2 = std::max({glm::dot(e01, e01), glm::dot(e02, e02), glm::dot(e12, e12)});
    const double length = glm::length(cross);
    // Written so that NaN and infinite coordinates also count as degenerate.
    if (!(length > kDegenerate * longest2) || !std::isfinite(length)) return {};
    return {cross / length, true};
}

// A vector's exact bits as a key, -0 folded into +0 so that it equals 0.
struct VectorBits {
    std::array<uint32_t, 3> bits;
    bool operator==(const VectorBits&) const = default;
};
struct VectorBitsHash {
    size_t operator()(const VectorBits& k) const {
        return (size_t(k.bits[0]) * 73856093u) ^ (size_t(k.bits[1]) * 19349663u) ^ (size_t(k.bits[2]) * 83492791u);
    }
};
VectorBits key_of(const glm::vec3& p) {
    VectorBits key{};
    for (int i = 0; i < 3; ++i) {
        const float x = p[i] + 0.0f;  // -0 + 0 = +0
        std::memcpy(&key.bits[i], &x, sizeof x);
    }
    return key;
}

// A vertex's copy for one normal: the normal's bits with -0 folded into +0, so that keys are equal
// exactly where the normals compare equal (they are never NaN).
struct CopyKey {
    uint32_t vertex;
    VectorBits normal;
    bool operator==(const CopyKey&) const = default;
};
struct CopyHash {
    size_t operator()(const CopyKey& k) const { return VectorBitsHash{}(k.normal) ^ (size_t(k.vertex) * 2654435761u); }
};

// The corners (3 * face + k) around each welded position, in face order, as offsets into one array.
struct Incidence {
    std::vector<uint32_t> group_of_vertex;
    std::vector<uint32_t> start;  // group g's corners are corners[start[g] .. start[g + 1])
    std::vector<uint32_t> corners;
};

// Positions are welded by their exact bits, -0 folded into +0 first so that it welds with 0. The groups
// are numbered in the order of their first vertices, by meshoptimizer's remap (an open-addressed
// table: a node-based unordered_map of the positions was half the normals of a 10^6-triangle mesh,
// counting its frees).
Incidence weld(const Mesh& mesh) {
    Incidence inc;
    const size_t n = mesh.positions.size();
    std::vector<glm::vec3> folded(n);
    for (size_t i = 0; i < n; ++i) folded[i] = mesh.positions[i] + glm::vec3(0.0f);  // -0 + 0 = +0
    inc.group_of_vertex.resize(n);
    const size_t groups = n ? meshopt_generateVertexRemap(inc.group_of_vertex.data(), nullptr, n, folded.data(), n, sizeof(glm::vec3)) : 0;
    inc.start.assign(groups + 1, 0);
    for (uint32_t v : mesh.indices) ++inc.start[inc.group_of_vertex[v] + 1];
    for (size_t g = 1; g < inc.start.size(); ++g) inc.start[g] += inc.start[g - 1];
    inc.corners.resize(mesh.indices.size());
    std::vector<uint32_t> fill(inc.start.begin(), inc.start.end() - 1);
    for (size_t c = 0; c < mesh.indices.size(); ++c) {
        inc.corners[fill[inc.group_of_vertex[mesh.indices[c]]]++] = static_cast<uint32_t>(c);
    }
    return inc;
}

double corner_weight(NormalMode mode, const glm::dvec3& p, const glm::dvec3& next, const glm::dvec3& prev) {
    const glm::dvec3 a = next - p, b = prev - p;
    switch (mode) {
    case NormalMode::Angle: return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
    case NormalMode::Area: return glm::length(glm::cross(a, b));  // twice the area; only ratios matter
    case NormalMode::Uniform: return 1;
    case NormalMode::Mesh: break;
    }
    return 0;
}

// A weighted sum of face normals, and the first face in it (by its place in the group), for the
// fallback where the sum cancels.
struct Sum {
    glm::dvec3 vector{0};
    double total = 0;
    uint32_t first = UINT32_MAX;  // an index into Incidence::corners
    void add(const glm::dvec3& v, double w, uint32_t i) {
        vector += v;
        total += w;
        first = std::min(first, i);
    }
    glm::vec3 normal(const std::vector<Face>& faces, const Incidence& inc) const {
        // A sum this small against its weights is cancellation (a two-sided sheet), not a direction.
        const double length = glm::length(vector);
        if (length > 1e-12 * total) return glm::vec3(vector / length);
        if (first != UINT32_MAX) return glm::vec3(faces[inc.corners[first] / 3].normal);
        return {0, 0, 1};
    }
};

// Up to this many corners at a position, a corner tests every face there.
constexpr uint32_t kFewCorners = 64;

// A group's usable faces, bucketed by normal into cubes of side 2/m, m about sqrt(k): for k normals on
// a curve (a cone's apex), about 3 sqrt(k) buckets of sqrt(k)/3 faces each.
struct NormalCells {
    struct Cell {
        glm::dvec3 lo{2}, hi{-2};  // the bounds of its members' normals
        Sum sum;                   // all its members
        std::vector<uint32_t> members;  // indices into Incidence::corners, in group order
    };
    std::vector<Cell> cells;  // in the order of their first members
};

NormalCells bucket_normals(uint32_t group, const Incidence& inc, const std::vector<Face>& faces, const std::vector<double>& weight) {
    const uint32_t k = inc.start[group + 1] - inc.start[group];
    const double m = std::max(1.0, std::floor(std::sqrt(double(k))));
    NormalCells out;
    std::unordered_map<uint64_t, uint32_t> cell_of_key;
    for (uint32_t i = inc.start[group]; i < inc.start[group + 1]; ++i) {
        const uint32_t corner = inc.corners[i];
        const Face& face = faces[corner / 3];
        if (!face.usable) continue;
        uint64_t key = 0;
        for (int a = 0; a < 3; ++a) key = (key << 21) + uint64_t(std::clamp((face.normal[a] + 1) / 2 * m, 0.0, m - 1));
        auto [it, added] = cell_of_key.emplace(key, uint32_t(out.cells.size()));
        if (added) out.cells.emplace_back();
        NormalCells::Cell& cell = out.cells[it->second];
        cell.lo = glm::min(cell.lo, face.normal);
        cell.hi = glm::max(cell.hi, face.normal);
        cell.sum.add(weight[corner] * face.normal, weight[corner], i);
        cell.members.push_back(i);
    }
    return out;
}

// What group_normal gives for a corner whose face has normal `own`, from the buckets: a bucket whose
// bounds put every member's dot with `own` clearly above min_dot (or clearly below) is taken (or left)
// whole, and the others member by member. A bucket all of whose members count adds its own sum either
// way, so corners that count the same faces add the same numbers in the same order, and equal sets
// still give bit-equal normals. The margin of 1e-9 is far above the bounds' rounding, so a member near
// min_dot is always tested as group_normal tests it.
glm::vec3 normal_within(const NormalCells& index, const glm::dvec3& own, double min_dot, const std::vector<Face>& faces,
                        const std::vector<double>& weight, const Incidence& inc) {
    Sum sum;
    for (const NormalCells::Cell& cell : index.cells) {
        double low = 0, high = 0;  // the least and greatest dot of `own` with a point in the bounds
        for (int a = 0; a < 3; ++a) {
            low += std::min(own[a] * cell.lo[a], own[a] * cell.hi[a]);
            high += std::max(own[a] * cell.lo[a], own[a] * cell.hi[a]);
        }
        if (high < min_dot - 1e-9) continue;
        if (low >= min_dot + 1e-9) {
            sum.add(cell.sum.vector, cell.sum.total, cell.sum.first);
            continue;
        }
        // Member by member, in one pass: the bucket's own sum where every member counts, else theirs.
        Sum part;
        size_t counted = 0;
        for (uint32_t i : cell.members) {
            const Face& face = faces[inc.corners[i] / 3];
            if (glm::dot(face.normal, own) < min_dot) continue;
            const double w = weight[inc.corners[i]];
            part.add(w * face.normal, w, i);
            ++counted;
        }
        const Sum& taken = counted == cell.members.size() ? cell.sum : part;
        if (counted) sum.add(taken.vector, taken.total, taken.first);
    }
    return sum.normal(faces, inc);
}

} // namespace

glm::vec3 face_normal(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2) {
    return glm::vec3(make_face(p0, p1, p2).normal);
}

void compute_vertex_normals(Mesh& mesh, NormalMode mode, double crease_angle_deg) {
    // Broken preconditions are the caller's bug, not bad input: invalid_argument, not InputError.
    const auto require = [](bool ok, const char* what) {
        if (!ok) throw std::invalid_argument(std::string("compute_vertex_normals: ") + what);
    };
    require(mode != NormalMode::Mesh, "NormalMode::Mesh names no weighting");
    require(!std::isnan(crease_angle_deg), "crease angle is NaN");
    require(mesh.indices.size() % 3 == 0, "index count is not a multiple of 3");
    const size_t vertex_count = mesh.positions.size();
    require(std::all_of(mesh.indices.begin(), mesh.indices.end(), [&](uint32_t v) { return v < vertex_count; }),
            "index out of range");

    const size_t corner_count = mesh.indices.size();
    std::vector<Face> faces(corner_count / 3);
    std::vector<double> weight(corner_count, 0.0);
    for (size_t f = 0; f < faces.size(); ++f) {
        const glm::dvec3 p[3] = {mesh.positions[mesh.indices[3 * f]], mesh.positions[mesh.indices[3 * f + 1]],
                                 mesh.positions[mesh.indices[3 * f + 2]]};
        faces[f] = make_face(p[0], p[1], p[2]);
        if (!faces[f].usable) continue;
        for (int k = 0; k < 3; ++k) weight[3 * f + k] = corner_weight(mode, p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
    }
    const Incidence inc = weld(mesh);

    // At 180 every face around a position counts, even one facing the opposite way (whose dot may round
    // to just below -1). Below it, a face counts for a corner when its normal is within the crease of the
    // corner's own face, the boundary included (faces split only at *more* than the crease); the 1e-12
    // keeps that true despite rounding, and keeps coplanar faces together at crease 0.
    const bool smooth_all = crease_angle_deg >= 180;
    const double min_dot = std::cos(glm::radians(std::clamp(crease_angle_deg, 0.0, 180.0))) - 1e-12;

    // The normal at a position (a group of welded vertices) from the faces around it that count for a
    // corner of face `own`; every face where `own` is null.
    const auto group_normal = [&](uint32_t group, const Face* own) -> glm::vec3 {
        Sum sum;
        for (uint32_t i = inc.start[group]; i < inc.start[group + 1]; ++i) {
            const uint32_t other = inc.corners[i];
            const Face& face = faces[other / 3];
            if (!face.usable) continue;
            // A degenerate corner has no direction of its own to compare with, so it takes all faces.
            if (own && own->usable && glm::dot(face.normal, own->normal) < min_dot) continue;
            sum.add(weight[other] * face.normal, weight[other], i);
        }
        return sum.normal(faces, inc);
    };
    // Where every corner at a position counts every face there, the corners' normals are the same, and
    // the position's is summed once: else a position that k faces share costs k² (the middle of a large
    // polygon's fan: 9000 corners took 0.4 s). That is so at 180, and below it where the faces there all
    // lie within half the crease (less a margin far above rounding) of their mean direction, since then
    // every two of them are within the crease. Elsewhere (a crease that splits) each corner sums its own.
    const double half_crease = glm::radians(std::clamp(crease_angle_deg, 0.0, 180.0)) / 2 - 1e-6;
    const auto every_face_counts = [&](uint32_t group) {
        if (smooth_all) return true;
        if (half_crease <= 0) return false;
        glm::dvec3 mean(0);
        for (uint32_t i = inc.start[group]; i < inc.start[group + 1]; ++i)
            if (faces[inc.corners[i] / 3].usable) mean += faces[inc.corners[i] / 3].normal;
        const double length = glm::length(mean);
        if (!(length > 0.5)) return false;  // too short a sum to divide by: the corners sum their own
        const double min_cos = std::cos(half_crease);
        for (uint32_t i = inc.start[group]; i < inc.start[group + 1]; ++i) {
            const Face& face = faces[inc.corners[i] / 3];
            if (face.usable && glm::dot(face.normal, mean / length) < min_cos) return false;
        }
        return true;
    };
    const size_t groups = inc.start.size() - 1;
    std::vector<glm::vec3> shared(groups);
    std::vector<bool> whole(groups);
    for (uint32_t g = 0; g < groups; ++g)
        if ((whole[g] = every_face_counts(g))) shared[g] = group_normal(g, nullptr);
    // A position that many faces share where the crease splits (a cone's apex): each corner would sum
    // them all, k² for k faces (100,000 took 17-27 s). There the faces are bucketed by normal once, and a
    // corner takes or leaves a whole bucket where it can tell from the bucket's bounds.
    std::unordered_map<uint32_t, NormalCells> cells;
    const auto corner_normal = [&](size_t c) -> glm::vec3 {
        const uint32_t group = inc.group_of_vertex[mesh.indices[c]];
        if (whole[group]) return shared[group];
        const Face& own = faces[c / 3];
        if (inc.start[group + 1] - inc.start[group] <= kFewCorners) return group_normal(group, &own);
        auto it = cells.find(group);
        if (it == cells.end()) it = cells.emplace(group, bucket_normals(group, inc, faces, weight)).first;
        // A degenerate corner takes every face, as in group_normal: every bucket whole.
        if (!own.usable) return normal_within(it->second, glm::dvec3(0), -std::numeric_limits<double>::infinity(), faces, weight, inc);
        return normal_within(it->second, own.normal, min_dot, faces, weight, inc);
    };

    // Each corner's normal goes to its vertex. The first normal a vertex gets keeps its index; a corner
    // whose normal differs (split by the crease) gets a copy of the vertex, shared with any other corner
    // of that vertex with the same normal. Corners with the same set of faces sum them in the same order,
    // so equal means bit-equal. Vertices in no triangle keep (0, 0, 1).
    std::vector<glm::vec3> normals(vertex_count, glm::vec3(0, 0, 1));
    std::vector<bool> assigned(vertex_count, false);
    // (original vertex, normal) -> its copy; hashed, as a cone's apex may need a copy for every corner.
    std::unordered_map<CopyKey, uint32_t, CopyHash> copies;
    for (size_t c = 0; c < corner_count; ++c) {
        const uint32_t v = mesh.indices[c];
        const glm::vec3 n = corner_normal(c);
        if (!assigned[v]) {
            normals[v] = n;
            assigned[v] = true;
            continue;
        }
        if (normals[v] == n) continue;
        const auto [it, added] = copies.emplace(CopyKey{v, key_of(n)}, static_cast<uint32_t>(mesh.positions.size()));
        if (added) {
            mesh.positions.push_back(mesh.positions[v]);
            normals.push_back(n);
        }
        mesh.indices[c] = it->second;
    }
    mesh.normals = std::move(normals);
}

} // namespace shadelab
