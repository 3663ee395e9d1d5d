// OBJ files through tinyobjloader, plus the checks it leaves out. tinyobjloader 2.0.0rc10 reads "nan",
// "inf" and words as 0, accepts out-of-range indices, drops faces of 1 or 2 vertices with a warning, and
// its ear clipper loses triangles of some convex polygons (about 1 in 200 random convex 5- to 9-gons).
// So the text is scanned here first, for the checks that need a line number, tinyobjloader parses the
// faces untriangulated, and polygons are triangulated here.
#include "mesh/obj.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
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
constexpr std::streamoff kMaxObjBytes = std::streamoff(512) << 20;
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
    if (size > kMaxObjBytes) fail(name, "too large: " + std::to_string(size >> 20) + " MiB, at most 512 MiB");
    std::string text(static_cast<size_t>(size), '\0');
    in.seekg(0);
    if (!in.read(text.data(), static_cast<std::streamsize>(text.size()))) fail(name, "cannot be read");
    return text;
}

bool is_blank(char c) {
    return c == ' ' || c == '\t';
}

// Calls fn(line_number, line) for each line, split as tinyobjloader splits them ("\n", "\r\n" or a
// lone "\r"), and cut at a NUL as its C-string parsing is. Each end is found by memchr, the next "\n"
// kept between lines so that a file of "\r" ends alone is not searched to its end for each line
// (find_first_of("\r\n") tested every character against the pair with a call each: a fifth of the
// bunny's read).
template <class Fn>
void for_each_line(std::string_view text, Fn fn) {
    const char* const begin = text.data();
    const size_t size = text.size();
    const auto find = [&](char c, size_t from, size_t to) {
        const void* at = std::memchr(begin + from, c, to - from);
        return at ? size_t(static_cast<const char*>(at) - begin) : to;
    };
    size_t number = 0, start = 0, newline = find('\n', 0, size);
    while (start < size) {
        if (newline < start) newline = find('\n', start, size);
        const size_t end = find('\r', start, newline);
        ++number;
        fn(number, std::string_view(begin + start, find('\0', start, end) - start));
        start = end == size ? size : end + ((begin[end] == '\r' && end + 1 < size && begin[end + 1] == '\n') ? 2 : 1);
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

// std::from_chars takes no leading '+', which strtod, atoi and tinyobjloader all take.
const char* skip_plus(const char* first, const char* last) {
    return last - first > 1 && *first == '+' && first[1] != '+' && first[1] != '-' ? first + 1 : first;
}

// Checks the first three numbers of a "v" or "vn" line: present, decimal numbers, and finite as floats.
// std::from_chars reads exactly the decimal forms tinyobjloader reads; strtod also takes hexadecimal,
// which tinyobjloader reads as 0 (a coordinate "0x1p1" once drew a vertex at 0 instead of 2).
void check_coordinates(const std::string& name, size_t line, std::string_view rest, const char* what) {
    for (size_t i = 0; i < 3; ++i) {
        const std::string_view word = next_word(rest);
        // The message is built only on failure, echoing at most 32 characters of the word.
        const auto bad = [&](const std::string& why) {
            const std::string shown = word.size() > 32 ? std::string(word.substr(0, 32)) + "..." : std::string(word);
            fail(at_line(name, line), std::string(what) + (word.empty() ? why : " coordinate '" + shown + "' " + why));
        };
        if (word.empty()) bad(" needs 3 coordinates, has " + std::to_string(i));
        const char* last = word.data() + word.size();
        double value = 0;
        const auto [end, error] = std::from_chars(skip_plus(word.data(), last), last, value);
        if (end != last) bad("is not a number");
        // Past a double's range either way: strtod tells an overflow (infinite) from an underflow (0,
        // which tinyobjloader reads too).
        if (error == std::errc::result_out_of_range) value = std::strtod(std::string(word).c_str(), nullptr);
        if (!std::isfinite(value)) bad("is not finite");
        if (std::fabs(value) > std::numeric_limits<float>::max()) bad("is too large for a float (not finite)");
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
        // An empty texture slot is only the middle of "v//vn"; "v/" alone is no form of corner.
        if (index.empty() && part == 1 && slash == std::string_view::npos) bad("has an empty texture coordinate index");
        if (!index.empty()) {
            const char* last = index.data() + index.size();
            long long value = 0;
            const auto [end, error] = std::from_chars(skip_plus(index.data(), last), last, value);
            if (end != last) bad("is not made of integers");
            if (value == 0 && error != std::errc::result_out_of_range) bad("has index 0 (OBJ indices start at 1; negative ones count back)");
            if (error == std::errc::result_out_of_range || value > std::numeric_limits<int>::max() || value < -std::numeric_limits<int>::max())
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
std::vector<FaceLine> scan(const std::string& name, std::string_view text) {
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

// OBJ statements are ASCII. A file in UTF-16 or UTF-32 has a zero byte beside each of their characters,
// which both readers take for the end of a line, so it would read as a file without faces. Its encoding
// is told by its byte order mark or, without one, by the zero bytes around its first character, where
// that is ASCII (as JSON's RFC 4627 tells them apart); the iconv name for it, or "" for neither.
std::string wide_encoding(std::string_view text) {
    using namespace std::literals;
    const auto starts = [&](std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; };
    if (starts("\x00\x00\xFE\xFF"sv)) return "UTF-32BE";
    if (starts("\xFF\xFE\x00\x00"sv)) return "UTF-32LE";  // before UTF-16LE's mark, its first two bytes
    if (starts("\xFE\xFF"sv)) return "UTF-16BE";
    if (starts("\xFF\xFE"sv)) return "UTF-16LE";
    const auto ascii = [&](size_t i) { return i < text.size() && ((text[i] >= 0x20 && text[i] < 0x7F) || text[i] == '\t' || text[i] == '\n' || text[i] == '\r'); };
    const auto zero = [&](size_t i) { return i < text.size() && text[i] == 0; };
    if (zero(0) && zero(1) && zero(2) && ascii(3)) return "UTF-32BE";
    if (ascii(0) && zero(1) && zero(2) && zero(3)) return "UTF-32LE";
    if (zero(0) && ascii(1)) return "UTF-16BE";
    if (ascii(0) && zero(1)) return "UTF-16LE";
    return "";
}

// The offset of the first byte that is not ASCII or UTF-8 text (malformed, overlong, a surrogate, past
// U+10FFFF, or a NUL), or npos.
size_t first_non_text(std::string_view s) {
    size_t i = 0;
    while (i < s.size()) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c == 0) return i;
        if (c < 0x80) {
            ++i;
            continue;
        }
        const size_t more = (c & 0xE0) == 0xC0 ? 1 : (c & 0xF0) == 0xE0 ? 2 : (c & 0xF8) == 0xF0 ? 3 : 0;
        if (more == 0 || i + more >= s.size()) return i;
        uint32_t code = c & (0x3Fu >> more);
        for (size_t k = 1; k <= more; ++k) {
            const auto d = static_cast<unsigned char>(s[i + k]);
            if ((d & 0xC0) != 0x80) return i;
            code = (code << 6) | (d & 0x3Fu);
        }
        const uint32_t least = more == 1 ? 0x80 : more == 2 ? 0x800 : 0x10000;
        if (code < least || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return i;
        i += more + 1;
    }
    return std::string_view::npos;
}

// The number of the line (as for_each_line counts them) that holds byte `offset` of `text`.
size_t line_of(std::string_view text, size_t offset) {
    size_t at = 0;
    for_each_line(text, [&](size_t number, std::string_view line) {
        if (size_t(line.data() - text.data()) <= offset) at = number;
    });
    return std::max<size_t>(at, 1);
}

// Reads a string in place, so that tinyobjloader's stream is not a second copy of a large file.
struct StringReader : std::streambuf {
    explicit StringReader(std::string_view text) {
        char* data = const_cast<char*>(text.data());  // streambuf wants char*, but a get area is only read
        setg(data, data, data + text.size());
    }
};

constexpr int kAbsent = -1;  // a corner without a normal or a texture coordinate
constexpr int kBefore = -2;  // a relative index that reaches back past the first element

// A corner's index as written (1-based, negative counting back from the `count` read so far, 0 where
// the slot is empty), made 0-based as tinyobjloader's LoadObj makes it.
int resolve(int written, size_t count) {
    if (written > 0) return written - 1;
    if (written == 0) return kAbsent;
    const long long at = static_cast<long long>(count) + written;
    return at < 0 ? kBefore : static_cast<int>(at);
}

// What tinyobjloader's callbacks hand over, in file order. Its LoadObj builds a vector of corners for
// each face and then its shapes (most of its time on a mesh like the bunny), none of which is used here.
struct Collected {
    const std::vector<FaceLine>* faces;  // the scan's, to match each face against its line
    std::vector<float> positions, normals;
    size_t texcoords = 0;
    std::vector<tinyobj::index_t> corners;
    size_t faces_seen = 0;
    bool matches = true;  // every face has the corners its line has
};

Collected collect(std::string_view text, const std::vector<FaceLine>& faces, const std::string& name) {
    Collected c;
    c.faces = &faces;
    tinyobj::callback_t cb;
    cb.vertex_cb = [](void* user, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z, tinyobj::real_t) {
        std::vector<float>& to = static_cast<Collected*>(user)->positions;
        to.insert(to.end(), {x, y, z});
    };
    cb.normal_cb = [](void* user, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z) {
        std::vector<float>& to = static_cast<Collected*>(user)->normals;
        to.insert(to.end(), {x, y, z});
    };
    cb.texcoord_cb = [](void* user, tinyobj::real_t, tinyobj::real_t, tinyobj::real_t) { ++static_cast<Collected*>(user)->texcoords; };
    cb.index_cb = [](void* user, tinyobj::index_t* corners, int count) {
        Collected& to = *static_cast<Collected*>(user);
        const std::vector<FaceLine>& lines = *to.faces;
        to.matches = to.matches && to.faces_seen < lines.size() && lines[to.faces_seen].count == size_t(count);
        ++to.faces_seen;
        for (int k = 0; k < count; ++k) {
            to.corners.push_back({resolve(corners[k].vertex_index, to.positions.size() / 3),
                                  resolve(corners[k].normal_index, to.normals.size() / 3), resolve(corners[k].texcoord_index, to.texcoords)});
        }
    };
    StringReader reader(text);
    std::istream stream(&reader);
    std::string warnings, errors;
    // No material reader: materials are not used here, so a missing .mtl file is no error. (rc10's
    // callback reader reports no errors of its own; the scan has made them already.)
    if (!tinyobj::LoadObjWithCallback(stream, cb, &c, nullptr, &warnings, &errors) || !errors.empty()) fail(name, one_line(errors));
    c.matches = c.matches && c.faces_seen == faces.size();
    return c;
}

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
    if (text.size() > size_t(kMaxObjBytes)) fail(name, "too large: at most 512 MiB");
    // A UTF-8 byte order mark (Windows tools write one) is no part of the first statement: left in, it
    // hid the first vertex from both readers, and the faces then pointed past the last.
    if (const std::string encoding = wide_encoding(text); !encoding.empty())
        fail(name, "is " + encoding + " text, not ASCII or UTF-8 as an OBJ file must be (iconv -f " + encoding +
                       " -t UTF-8 converts it)");
    std::string_view body = text;
    if (body.substr(0, 3) == "\xEF\xBB\xBF") body.remove_prefix(3);
    const std::vector<FaceLine> face_lines = scan(name, body);

    const Collected c = collect(body, face_lines, name);
    for (float x : c.positions) {
        if (!std::isfinite(x)) fail(name, "a vertex coordinate is not finite");
    }
    for (float x : c.normals) {
        if (!std::isfinite(x)) fail(name, "a normal coordinate is not finite");
    }
    if (!c.matches) fail(name, "unsupported face syntax (faces do not match their lines)");
    const std::vector<tinyobj::index_t>& corners = c.corners;

    const int position_count = static_cast<int>(c.positions.size() / 3);
    const int normal_count = static_cast<int>(c.normals.size() / 3);
    const int texcoord_count = static_cast<int>(c.texcoords);
    bool has_normals = true;
    size_t next = 0;
    for (const FaceLine& face : face_lines) {
        for (size_t k = 0; k < face.count; ++k, ++next) {
            const tinyobj::index_t& corner = corners[next];
            // A relative index is resolved against what was read before its line, not the whole file.
            const auto out_of_range = [&](int index, const char* what, int count, const char* plural) {
                const std::string why = index == kBefore ? std::string("it counts back past the first ") + what
                                                         : "the file has " + std::to_string(count) + " " + (count == 1 ? what : plural);
                fail(at_line(name, face.line), std::string(what) + " index out of range in '" + written_corner(face, k) + "' (" + why + ")");
            };
            if (corner.vertex_index < 0 || corner.vertex_index >= position_count) {
                out_of_range(corner.vertex_index, "vertex", position_count, "vertices");
            }
            if (corner.normal_index < kAbsent || corner.normal_index >= normal_count) {
                out_of_range(corner.normal_index, "normal", normal_count, "normals");
            }
            if (corner.normal_index < 0) has_normals = false;
            // Texture coordinates are not used, but one that points nowhere still marks a broken file.
            if (corner.texcoord_index < kAbsent || corner.texcoord_index >= texcoord_count) {
                out_of_range(corner.texcoord_index, "texture coordinate", texcoord_count, "texture coordinates");
            }
        }
    }

    // A vertex is a (position, normal) pair; without normals, the position alone. Most positions come
    // with one normal, so each position's first vertex is found by its index, and only the later pairs
    // of a position with another normal (a crease in the file) by a hash. Vertices are made in the order
    // their pairs are first seen, either way.
    Mesh mesh;
    bool zero_normal = false;
    constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
    std::vector<uint32_t> first_vertex(size_t(position_count), kNone);
    std::vector<int> first_normal(has_normals ? size_t(position_count) : 0);
    std::unordered_map<uint64_t, uint32_t> other_vertex;
    const auto make_vertex = [&](const tinyobj::index_t& corner) {
        const float* p = &c.positions[3 * size_t(corner.vertex_index)];
        mesh.positions.emplace_back(p[0], p[1], p[2]);
        if (has_normals) {
            const float* q = &c.normals[3 * size_t(corner.normal_index)];
            const glm::dvec3 normal(q[0], q[1], q[2]);
            const double length = glm::length(normal);
            zero_normal = zero_normal || !(length > 0);
            mesh.normals.push_back(length > 0 ? glm::vec3(normal / length) : glm::vec3(0, 0, 1));
        }
        return static_cast<uint32_t>(mesh.positions.size() - 1);
    };
    const auto vertex = [&](const tinyobj::index_t& corner) {
        const size_t at = size_t(corner.vertex_index);
        if (first_vertex[at] == kNone) {
            if (has_normals) first_normal[at] = corner.normal_index;
            return first_vertex[at] = make_vertex(corner);
        }
        if (!has_normals || first_normal[at] == corner.normal_index) return first_vertex[at];
        const uint64_t key = (uint64_t(uint32_t(corner.vertex_index)) << 32) | uint32_t(corner.normal_index);
        const auto found = other_vertex.find(key);
        if (found != other_vertex.end()) return found->second;
        return other_vertex[key] = make_vertex(corner);
    };

    std::vector<glm::dvec3> polygon;
    std::vector<uint32_t> ids, triangles;
    next = 0;
    for (const FaceLine& face : face_lines) {
        if (face.count == 3) {  // what triangulate() makes of a triangle, without its allocations
            for (size_t k = 0; k < 3; ++k, ++next) mesh.indices.push_back(vertex(corners[next]));
            continue;
        }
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

    if (mesh.indices.empty()) {
        // Without a face, a byte that is not text says more than "no faces" does: it is likely no OBJ
        // file at all. (With faces, such bytes are in comments or names, and harmless.)
        if (const size_t at = first_non_text(body); at != std::string_view::npos) {
            char byte[8];
            std::snprintf(byte, sizeof(byte), "0x%02X", static_cast<unsigned char>(body[at]));
            fail(at_line(name, line_of(body, at)),
                 std::string("byte ") + byte + " is not ASCII or UTF-8 text, and the file has no faces: is it an OBJ file?");
        }
        fail(name, "no triangles (the file has no faces)");
    }
    // A zero normal has no direction to shade with; leave normals to be recomputed instead.
    if (zero_normal) mesh.normals.clear();
    return mesh;
}

} // namespace shadelab
