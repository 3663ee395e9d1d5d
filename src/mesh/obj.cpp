// OBJ files through tinyobjloader, plus the checks it leaves out. tinyobjloader 2.0.0rc10 reads "nan",
// "inf" and words as 0, accepts out-of-range indices, drops faces of 1 or 2 vertices with a warning, and
// its ear clipper loses triangles of some convex polygons (about 1 in 200 random convex 5- to 9-gons).
// So the text is scanned here first, for the checks that need a line number, tinyobjloader parses the
// faces untriangulated, and polygons are triangulated here.
#include "mesh/obj.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <istream>
#include <limits>
#include <numeric>
#include <streambuf>
#include <string>
#include <string_view>
#include <unordered_map>

#include "util/error.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
    throw InputError(where + ": " + what);
}

std::string at_line(const std::string& name, size_t line) {
    return name + ":" + std::to_string(line);
}

// tinyobjloader's messages run over several lines; ours are one.
std::string one_line(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '\n' || c == '\r') {
            if (!out.empty() && out.back() != ' ') out += ' ';
        } else {
            out += c;
        }
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out.empty() ? "cannot be parsed" : out;
}

// Bounds, so that a hostile file is refused at once instead of being read into gigabytes of memory:
// a million-triangle OBJ is about 60 MiB, and no real OBJ statement is anywhere near 64 KiB long.
constexpr std::streamoff kMaxFileBytes = std::streamoff(512) << 20;
constexpr size_t kMaxLineBytes = 64u << 10;

std::string read_file(const fs::path& path, const std::string& name) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec && ec != std::errc::no_such_file_or_directory) fail(name, "cannot access: " + ec.message());
    if (!fs::exists(status)) fail(name, "no such file");
    if (fs::is_directory(status)) fail(name, "is a directory, not an OBJ file");
    if (!fs::is_regular_file(status)) fail(name, "is not a regular file");
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) fail(name, std::string("cannot open: ") + std::strerror(errno));
    const std::streamoff size = in.tellg();
    if (size < 0) fail(name, "cannot be read");
    if (size > kMaxFileBytes) fail(name, "too large: " + std::to_string(size >> 20) + " MiB, at most 512 MiB");
    std::string text(static_cast<size_t>(size), '\0');
    in.seekg(0);
    if (!in.read(text.data(), static_cast<std::streamsize>(text.size()))) fail(name, "cannot be read");
    return text;
}

bool is_blank(char c) {
    return c == ' ' || c == '\t';
}

// Calls fn(line_number, line) for each line, split as tinyobjloader splits them ("\n", "\r\n" or a
// lone "\r"), and cut at a NUL as its C-string parsing is.
template <class Fn>
void for_each_line(std::string_view text, Fn fn) {
    size_t number = 0;
    while (!text.empty()) {
        const size_t end = std::min(text.find_first_of("\r\n"), text.size());
        std::string_view line = text.substr(0, end);
        ++number;
        line = line.substr(0, line.find('\0'));
        fn(number, line);
        size_t next = end;
        if (next < text.size()) {
            next += (text[next] == '\r' && next + 1 < text.size() && text[next + 1] == '\n') ? 2 : 1;
        }
        text.remove_prefix(next);
    }
}

// Takes the next blank-separated word off the front of s; empty when there is none.
std::string_view next_word(std::string_view& s) {
    size_t i = 0;
    while (i < s.size() && is_blank(s[i])) ++i;
    size_t j = i;
    while (j < s.size() && !is_blank(s[j])) ++j;
    const std::string_view word = s.substr(i, j - i);
    s.remove_prefix(j);
    return word;
}

// Checks the first three numbers of a "v" or "vn" line: present, numbers, and finite as floats.
// (strtod follows LC_NUMERIC; the program keeps the "C" locale.)
void check_coordinates(const std::string& name, size_t line, std::string_view rest, const char* what) {
    for (size_t i = 0; i < 3; ++i) {
        const std::string_view word = next_word(rest);
        const auto bad = [&](const std::string& why) { fail(at_line(name, line), std::string(what) + why); };
        if (word.empty()) bad(" needs 3 coordinates, has " + std::to_string(i));
        const std::string text(word);
        // Echo at most 32 characters of it, so that the message stays a short line.
        const std::string shown = text.size() > 32 ? text.substr(0, 32) + "..." : text;
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end != text.c_str() + text.size()) bad(" coordinate '" + shown + "' is not a number");
        if (!std::isfinite(value)) bad(" coordinate '" + shown + "' is not finite");
        if (std::fabs(value) > std::numeric_limits<float>::max()) {
            bad(" coordinate '" + shown + "' is too large for a float (not finite)");
        }
    }
}

// Checks one corner of a face as written: "v", "v/vt", "v//vn" or "v/vt/vn", each a non-zero integer
// that fits an int. tinyobjloader reads "1a" as 1, wraps 4294967299 to 3, and reports 0 with a message
// of its own without the line; each of those would draw a wrong picture or say less than this does.
void check_corner(const std::string& name, size_t line, std::string_view corner) {
    // The message is built only on failure: this runs for every corner of every face.
    const auto bad = [&](const char* why) {
        fail(at_line(name, line), "face corner '" + std::string(corner.substr(0, 32)) + "' " + why);
    };
    std::string_view rest = corner;
    for (int part = 0;; ++part) {
        const size_t slash = rest.find('/');
        const std::string_view index = rest.substr(0, slash);
        if (part > 2) bad("has more than three indices (v/vt/vn)");
        if (index.empty() && part != 1) bad(part == 0 ? "has no vertex index" : "has an empty normal index");
        if (!index.empty()) {
            const std::string text(index);
            char* end = nullptr;
            errno = 0;
            const long long value = std::strtoll(text.c_str(), &end, 10);
            if (end != text.c_str() + text.size() || !std::isdigit(static_cast<unsigned char>(text.back())))
                bad("is not made of integers");
            if (value == 0) bad("has index 0 (OBJ indices start at 1; negative ones count back)");
            if (errno == ERANGE || value > std::numeric_limits<int>::max() || value < -std::numeric_limits<int>::max())
                bad("has an index too large for any file");
        }
        if (slash == std::string_view::npos) break;
        rest.remove_prefix(slash + 1);
    }
}

struct FaceLine {
    size_t line;
    std::string_view corners;  // the text after "f", for the corner counts and for messages
    size_t count;
};

// The k-th corner of a face as written, e.g. "3//7".
std::string written_corner(const FaceLine& face, size_t k) {
    std::string_view rest = face.corners;
    std::string_view word;
    for (size_t i = 0; i <= k; ++i) word = next_word(rest);
    return std::string(word);
}

// The file's faces in order, each with its line and corners; rejects short faces and non-finite
// or malformed coordinates. Statements are recognised exactly as tinyobjloader recognises them.
std::vector<FaceLine> scan(const std::string& name, const std::string& text) {
    std::vector<FaceLine> faces;
    for_each_line(text, [&](size_t number, std::string_view line) {
        if (line.size() > kMaxLineBytes) fail(at_line(name, number), "line longer than 64 KiB: not an OBJ file?");
        while (!line.empty() && is_blank(line.front())) line.remove_prefix(1);
        if (line.size() >= 2 && line[0] == 'v' && is_blank(line[1])) {
            check_coordinates(name, number, line.substr(2), "vertex");
        } else if (line.size() >= 3 && line[0] == 'v' && line[1] == 'n' && is_blank(line[2])) {
            check_coordinates(name, number, line.substr(3), "normal");
        } else if (line.size() >= 2 && line[0] == 'f' && is_blank(line[1])) {
            // One walk over the corners both checks and counts them.
            size_t count = 0;
            std::string_view corners = line.substr(2);
            for (std::string_view c = next_word(corners); !c.empty(); c = next_word(corners), ++count) check_corner(name, number, c);
            if (count < 3) {
                fail(at_line(name, number), "face needs at least 3 vertices, has " + std::to_string(count));
            }
            faces.push_back({number, line.substr(2), count});
        }
    });
    return faces;
}

// Reads a string in place, so that tinyobjloader's stream is not a second copy of a large file.
struct StringReader : std::streambuf {
    explicit StringReader(const std::string& text) {
        char* data = const_cast<char*>(text.data());  // streambuf wants char*, but a get area is only read
        setg(data, data, data + text.size());
    }
};

bool inside_or_on(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& q,
                  const glm::dvec3& normal) {
    return glm::dot(glm::cross(b - a, q - a), normal) >= 0 && glm::dot(glm::cross(c - b, q - b), normal) >= 0 &&
           glm::dot(glm::cross(a - c, q - c), normal) >= 0;
}

// Ear clipping in the polygon's own plane, keeping its winding; corner indices go to `out`. A convex
// polygon comes out as the fan from its first corner. If no ear is found (a self-intersecting or fully
// degenerate polygon) the rest is fanned, so every corner still ends up in a triangle.
void triangulate(const std::vector<glm::dvec3>& p, std::vector<uint32_t>& out) {
    // Newell's normal: the polygon's facing, robust to collinear corners and slight non-planarity.
    glm::dvec3 normal(0);
    for (size_t i = 0; i < p.size(); ++i) normal += glm::cross(p[i], p[(i + 1) % p.size()]);
    auto convex = [&](uint32_t a, uint32_t b, uint32_t c) { return glm::dot(glm::cross(p[b] - p[a], p[c] - p[b]), normal) > 0; };

    std::vector<uint32_t> left(p.size());
    std::iota(left.begin(), left.end(), 0u);
    // Whether the corner at left[at] is reflex or flat between its neighbours in `left`.
    auto reflex_at = [&](size_t at) {
        const size_t n = left.size();
        return !convex(left[(at + n - 1) % n], left[at], left[(at + 1) % n]);
    };
    // Only a corner that is not convex can lie in a candidate ear of a simple polygon (mapbox's earcut
    // tests only those too), so only those are tested: a convex face of n corners takes n tests, not
    // n². A cut changes only the two corners beside it, which are looked at again.
    std::vector<uint32_t> reflex;
    for (size_t at = 0; at < left.size(); ++at)
        if (reflex_at(at)) reflex.push_back(left[at]);
    // The search for the next ear starts where the last one was cut, where a new ear most often is:
    // starting from the first corner each time made a long spiral-shaped face cubic in its corners.
    size_t start = 0;
    while (left.size() > 3) {
        const size_t m = left.size();
        bool clipped = false;
        for (size_t step = 0; step < m && !clipped; ++step) {
            const size_t k = (start + step) % m;
            const size_t i = (k + 1) % m;
            const uint32_t a = left[k], b = left[i], c = left[(i + 1) % m];
            if (!convex(a, b, c)) continue;
            const bool blocked = std::any_of(reflex.begin(), reflex.end(), [&](uint32_t q) {
                return q != a && q != b && q != c && inside_or_on(p[a], p[b], p[c], p[q], normal);
            });
            if (blocked) continue;
            out.insert(out.end(), {a, b, c});
            left.erase(left.begin() + static_cast<std::ptrdiff_t>(i));
            start = i == 0 ? k - 1 : k;  // where corner a now is
            clipped = true;
            // a and c have new neighbours: each is in `reflex` exactly when it is not convex now.
            for (size_t at : {start, (start + 1) % left.size()}) {
                const bool now = reflex_at(at);
                const auto found = std::find(reflex.begin(), reflex.end(), left[at]);
                if (now && found == reflex.end()) reflex.push_back(left[at]);
                if (!now && found != reflex.end()) reflex.erase(found);
            }
        }
        if (!clipped) break;
    }
    for (size_t i = 1; i + 1 < left.size(); ++i) out.insert(out.end(), {left[0], left[i], left[i + 1]});
}

} // namespace

Mesh load_obj(const fs::path& path) {
    const std::string name = path.string();
    return parse_obj(read_file(path, name), name);
}

Mesh parse_obj(const std::string& text, const std::string& name) {
    if (text.size() > size_t(kMaxFileBytes)) fail(name, "too large: at most 512 MiB");
    const std::vector<FaceLine> face_lines = scan(name, text);

    // No material reader: materials are not used here, so a missing .mtl file is no error.
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warnings, errors;
    StringReader reader(text);
    std::istream stream(&reader);
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warnings, &errors, &stream, nullptr,
                          /*triangulate=*/false, /*default_vcols_fallback=*/false)) {
        fail(name, one_line(errors));
    }
    for (float x : attrib.vertices) {
        if (!std::isfinite(x)) fail(name, "a vertex coordinate is not finite");
    }
    for (float x : attrib.normals) {
        if (!std::isfinite(x)) fail(name, "a normal coordinate is not finite");
    }

    // Shapes hold the faces in file order, so the scan's list gives each face its line and size (the
    // shapes' own per-face counts are bytes, and wrap at 256).
    std::vector<tinyobj::index_t> corners;
    for (const tinyobj::shape_t& shape : shapes) {
        corners.insert(corners.end(), shape.mesh.indices.begin(), shape.mesh.indices.end());
    }
    size_t scanned = 0;
    for (const FaceLine& face : face_lines) scanned += face.count;
    if (scanned != corners.size()) fail(name, "unsupported face syntax (faces do not match their lines)");

    const int position_count = static_cast<int>(attrib.vertices.size() / 3);
    const int normal_count = static_cast<int>(attrib.normals.size() / 3);
    const int texcoord_count = static_cast<int>(attrib.texcoords.size() / 2);
    bool has_normals = true;
    size_t next = 0;
    for (const FaceLine& face : face_lines) {
        for (size_t k = 0; k < face.count; ++k, ++next) {
            const tinyobj::index_t& corner = corners[next];
            const auto out_of_range = [&](const char* what, int count, const char* plural) {
                fail(at_line(name, face.line), std::string(what) + " index out of range in '" + written_corner(face, k) +
                                                   "' (the file has " + std::to_string(count) + " " + (count == 1 ? what : plural) + ")");
            };
            if (corner.vertex_index < 0 || corner.vertex_index >= position_count) {
                out_of_range("vertex", position_count, "vertices");
            }
            // -1 is tinyobjloader's "no normal"; a relative index that lands on -1 reads the same, and so is
            // taken as a missing normal (the normals are then recomputed).
            if (corner.normal_index < -1 || corner.normal_index >= normal_count) {
                out_of_range("normal", normal_count, "normals");
            }
            if (corner.normal_index < 0) has_normals = false;
            // Texture coordinates are not used, but one that points nowhere still marks a broken file.
            if (corner.texcoord_index < -1 || corner.texcoord_index >= texcoord_count) {
                out_of_range("texture coordinate", texcoord_count, "texture coordinates");
            }
        }
    }

    // A vertex is a (position, normal) pair; without normals, the position alone.
    Mesh mesh;
    bool zero_normal = false;
    std::unordered_map<uint64_t, uint32_t> vertex_of;
    const auto vertex = [&](const tinyobj::index_t& corner) {
        const int n = has_normals ? corner.normal_index : 0;
        const uint64_t key = (uint64_t(uint32_t(corner.vertex_index)) << 32) | uint32_t(n);
        auto [it, added] = vertex_of.emplace(key, static_cast<uint32_t>(mesh.positions.size()));
        if (added) {
            const float* p = &attrib.vertices[3 * size_t(corner.vertex_index)];
            mesh.positions.emplace_back(p[0], p[1], p[2]);
            if (has_normals) {
                const float* q = &attrib.normals[3 * size_t(n)];
                const glm::dvec3 normal(q[0], q[1], q[2]);
                const double length = glm::length(normal);
                zero_normal = zero_normal || !(length > 0);
                mesh.normals.push_back(length > 0 ? glm::vec3(normal / length) : glm::vec3(0, 0, 1));
            }
        }
        return it->second;
    };

    std::vector<glm::dvec3> polygon;
    std::vector<uint32_t> ids, triangles;
    next = 0;
    for (const FaceLine& face : face_lines) {
        polygon.clear();
        ids.clear();
        triangles.clear();
        for (size_t k = 0; k < face.count; ++k, ++next) {
            ids.push_back(vertex(corners[next]));
            polygon.push_back(mesh.positions[ids.back()]);
        }
        triangulate(polygon, triangles);
        for (uint32_t t : triangles) mesh.indices.push_back(ids[t]);
    }

    if (mesh.indices.empty()) fail(name, "no triangles (the file has no faces)");
    // A zero normal has no direction to shade with; leave normals to be recomputed instead.
    if (zero_normal) mesh.normals.clear();
    return mesh;
}

} // namespace shadelab
