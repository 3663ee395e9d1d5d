// Tessellated primitives. Positions and normals are computed in double from the analytic surface and
// rounded once; seam and pole vertices are placed by the same formula as the vertex they duplicate, so
// copies at the same place are bit-identical and compute_vertex_normals welds them.
#include "mesh/primitives.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <utility>

#include "util/error.h"

namespace shadelab {
namespace {

void require(bool ok, const std::string& what) {
    if (!ok) throw InputError(what);
}

void require_vertex_count(const char* primitive, double count) {
    require(count <= kMaxMeshVertices, std::string(primitive) + ": too many vertices (" +
                                       std::to_string(static_cast<long long>(count)) + ", at most " +
                                       std::to_string(static_cast<long long>(kMaxMeshVertices)) + ")");
}

uint32_t add_vertex(Mesh& mesh, const glm::dvec3& position, const glm::dvec3& normal) {
    mesh.positions.push_back(glm::vec3(position));
    mesh.normals.push_back(glm::vec3(glm::normalize(normal)));
    return static_cast<uint32_t>(mesh.positions.size() - 1);
}

void add_triangle(Mesh& mesh, uint32_t a, uint32_t b, uint32_t c) {
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// Two triangles per cell of a grid whose vertex (col, row) is first + row * (cols + 1) + col. They face
// along cross(d/dcol, d/drow), so each caller orders its parameters to make that the outside.
void add_grid(Mesh& mesh, uint32_t first, int cols, int rows) {
    const auto at = [&](int col, int row) { return first + static_cast<uint32_t>(row * (cols + 1) + col); };
    for (int row = 0; row < rows; ++row) {
        for (int col = 0; col < cols; ++col) {
            const uint32_t a = at(col, row), d = at(col + 1, row), b = at(col, row + 1), c = at(col + 1, row + 1);
            add_triangle(mesh, a, d, b);
            add_triangle(mesh, d, c, b);
        }
    }
}

glm::dvec3 sphere_point(int ring, int rings, int segment, int segments) {
    const double theta = std::numbers::pi * ring / rings;                       // 0 at +Y
    const double phi = 2 * std::numbers::pi * (segment % segments) / segments;  // the seam column repeats column 0
    return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

} // namespace

Mesh make_sphere(int segments, int rings) {
    require(segments >= 3, "sphere: segments must be at least 3 (got " + std::to_string(segments) + ")");
    require(rings >= 2, "sphere: rings must be at least 2 (got " + std::to_string(rings) + ")");
    require_vertex_count("sphere", sphere_vertex_count(segments, rings));

    // Vertices: the north pole, rings - 1 interior rings of segments + 1 (the seam column doubled), the
    // south pole. With phi growing from +X towards +Z and theta from +Y down, cross(d/dphi, d/dtheta)
    // points out, so phi is the grid's column and theta its row.
    Mesh mesh;
    const uint32_t north = add_vertex(mesh, {0, 1, 0}, {0, 1, 0});
    const uint32_t first = static_cast<uint32_t>(mesh.positions.size());
    for (int ring = 1; ring < rings; ++ring) {
        for (int segment = 0; segment <= segments; ++segment) {
            const glm::dvec3 p = sphere_point(ring, rings, segment, segments);
            add_vertex(mesh, p, p);
        }
    }
    const uint32_t south = add_vertex(mesh, {0, -1, 0}, {0, -1, 0});

    // The caps are the grid's first and last rows with one corner collapsed into the pole.
    const auto ring_vertex = [&](int ring, int segment) {
        return first + static_cast<uint32_t>((ring - 1) * (segments + 1) + segment);
    };
    for (int segment = 0; segment < segments; ++segment) {
        add_triangle(mesh, north, ring_vertex(1, segment + 1), ring_vertex(1, segment));
    }
    add_grid(mesh, first, segments, rings - 2);
    for (int segment = 0; segment < segments; ++segment) {
        add_triangle(mesh, ring_vertex(rings - 1, segment), ring_vertex(rings - 1, segment + 1), south);
    }
    return mesh;
}

Mesh make_icosphere(int subdivisions) {
    require(subdivisions >= 0 && subdivisions <= 10,
            "icosphere: subdivisions must be in [0, 10] (got " + std::to_string(subdivisions) + ")");
    require_vertex_count("icosphere", icosphere_vertex_count(subdivisions));

    // The icosahedron's 12 corners are the cyclic permutations of (0, +-1, +-t), t the golden ratio;
    // its faces are listed counter-clockwise seen from outside.
    const double t = (1 + std::sqrt(5.0)) / 2;
    const std::array<glm::dvec3, 12> corners = {{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                                 {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                                 {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}}};
    Mesh mesh;
    for (const glm::dvec3& c : corners) {
        add_vertex(mesh, glm::normalize(c), c);
    }
    mesh.indices = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6,
                    7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10,
                    8, 6, 7, 9, 8, 1};

    // Each face becomes four. Midpoints are shared through the edge they split, so the mesh stays
    // welded; they are pushed out to the sphere in double from the (already rounded) end points.
    for (int level = 0; level < subdivisions; ++level) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoint_of;
        const auto midpoint = [&](uint32_t a, uint32_t b) {
            const std::pair<uint32_t, uint32_t> key = std::minmax(a, b);
            auto it = midpoint_of.find(key);
            if (it != midpoint_of.end()) return it->second;
            const glm::dvec3 m = glm::normalize(glm::dvec3(mesh.positions[a]) + glm::dvec3(mesh.positions[b]));
            const uint32_t id = add_vertex(mesh, m, m);
            midpoint_of.emplace(key, id);
            return id;
        };
        std::vector<uint32_t> coarse;
        coarse.swap(mesh.indices);
        for (size_t i = 0; i < coarse.size(); i += 3) {
            const uint32_t a = coarse[i], b = coarse[i + 1], c = coarse[i + 2];
            const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            add_triangle(mesh, a, ab, ca);
            add_triangle(mesh, b, bc, ab);
            add_triangle(mesh, c, ca, bc);
            add_triangle(mesh, ab, bc, ca);
        }
    }
    return mesh;
}

Mesh make_torus(double major, double minor, int segments, int rings) {
    // minor < major keeps the hole open: otherwise the inner side passes through the axis and its
    // triangles collapse or turn inside out.
    require(std::isfinite(major) && std::isfinite(minor) && minor > 0 && minor < major,
            "torus: needs 0 < minor < major (got major " + std::to_string(major) + ", minor " +
                std::to_string(minor) + ")");
    require(segments >= 3, "torus: segments must be at least 3 (got " + std::to_string(segments) + ")");
    require(rings >= 3, "torus: rings must be at least 3 (got " + std::to_string(rings) + ")");
    require_vertex_count("torus", torus_vertex_count(segments, rings));

    // u goes around Y (segments), v around the tube (rings); both seams are doubled. The outward normal
    // is n = cos v * d(u) + sin v * Y with d(u) = (cos u, 0, sin u), and the surface p = major d + minor n.
    // cross(d/dv, d/du) is outward, so v is the grid's column and u its row.
    Mesh mesh;
    for (int segment = 0; segment <= segments; ++segment) {
        const double u = 2 * std::numbers::pi * (segment % segments) / segments;
        const glm::dvec3 d(std::cos(u), 0, std::sin(u));
        for (int ring = 0; ring <= rings; ++ring) {
            const double v = 2 * std::numbers::pi * (ring % rings) / rings;
            const glm::dvec3 n = std::cos(v) * d + std::sin(v) * glm::dvec3(0, 1, 0);
            add_vertex(mesh, major * d + minor * n, n);
        }
    }
    add_grid(mesh, 0, rings, segments);
    return mesh;
}

Mesh make_cube() {
    // Face (axis, sign) spans u = e[axis+1], v = e[axis+2] (swapped on the negative side), so that
    // u x v is the face normal and corners taken in the order (-,-), (+,-), (+,+), (-,+) run
    // counter-clockwise seen from outside.
    Mesh mesh;
    for (int axis = 0; axis < 3; ++axis) {
        for (double sign : {1.0, -1.0}) {
            glm::dvec3 n(0), u(0), v(0);
            n[axis] = sign;
            u[(axis + 1) % 3] = 1;
            v[(axis + 2) % 3] = 1;
            if (sign < 0) std::swap(u, v);
            const uint32_t first = static_cast<uint32_t>(mesh.positions.size());
            for (const auto& [s, t] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
                add_vertex(mesh, n + s * u + t * v, n);
            }
            add_triangle(mesh, first, first + 1, first + 2);
            add_triangle(mesh, first, first + 2, first + 3);
        }
    }
    return mesh;
}

Mesh make_plane(int subdivisions) {
    require(subdivisions >= 1,
            "plane: subdivisions must be at least 1 (got " + std::to_string(subdivisions) + ")");
    require_vertex_count("plane", plane_vertex_count(subdivisions));

    // cross(d/dz, d/dx) = +Y, so z is the grid's column and x its row. (2i - n) / n hits -1, 0 and 1
    // exactly, so the edges lie exactly on the square.
    Mesh mesh;
    const double n = subdivisions;
    for (int row = 0; row <= subdivisions; ++row) {
        for (int col = 0; col <= subdivisions; ++col) {
            add_vertex(mesh, {(2 * row - n) / n, 0, (2 * col - n) / n}, {0, 1, 0});
        }
    }
    add_grid(mesh, 0, subdivisions, subdivisions);
    return mesh;
}

// A pole vertex at each end and (segments + 1) per inner ring (the seam column repeats column 0).
double sphere_vertex_count(int segments, int rings) { return 2 + (rings - 1.0) * (segments + 1.0); }
// V - E + F = 2 with F = 20 * 4^s and E = 3F / 2.
double icosphere_vertex_count(int subdivisions) { return 10 * std::pow(4.0, subdivisions) + 2; }
double torus_vertex_count(int segments, int rings) { return (segments + 1.0) * (rings + 1.0); }
double cube_vertex_count() { return 24; }
double plane_vertex_count(int subdivisions) { return (subdivisions + 1.0) * (subdivisions + 1.0); }

} // namespace shadelab
