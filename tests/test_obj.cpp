// OBJ loading: triangulation keeps the winding, normals come through or are left to be recomputed,
// and every malformed file is an InputError naming the file (and the line, where there is one).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "mesh/normals.h"
#include "mesh/obj.h"
#include "util/error.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

fs::path data_dir() {
    if (const char* dir = std::getenv("SHADELAB_TEST_DATA")) return dir;
    return fs::path(__FILE__).parent_path() / "data";
}

fs::path data(const char* name) {
    return data_dir() / name;
}

// The message of the InputError that loading `path` throws; fails the test if it throws nothing.
std::string load_error(const fs::path& path) {
    try {
        load_obj(path);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << path << " loaded, but should not";
    return "";
}

void expect_contains(const std::string& message, const std::string& part) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << message << "' lacks '" << part << "'";
}

// Every message is one line that starts with the file name as given.
void expect_error(const char* file, const std::string& part) {
    const fs::path path = data(file);
    const std::string message = load_error(path);
    EXPECT_EQ(message.rfind(path.string() + ":", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    expect_contains(message, part);
}

double area(const Mesh& mesh, size_t t, glm::dvec3* normal = nullptr) {
    const glm::dvec3 a = mesh.positions[mesh.indices[3 * t]], b = mesh.positions[mesh.indices[3 * t + 1]],
                     c = mesh.positions[mesh.indices[3 * t + 2]];
    const glm::dvec3 cross = glm::cross(b - a, c - a);
    if (normal) *normal = cross;
    return glm::length(cross) / 2;
}

// All triangles face +Z and together cover `expected_area` (so none is lost and none overlaps).
void expect_planar_tiling(const Mesh& mesh, double expected_area) {
    double total = 0;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        glm::dvec3 cross;
        total += area(mesh, t, &cross);
        EXPECT_GT(cross.z, 0.0) << "triangle " << t << " lost the counter-clockwise winding";
        EXPECT_NEAR(cross.x, 0.0, 1e-9);
        EXPECT_NEAR(cross.y, 0.0, 1e-9);
    }
    EXPECT_NEAR(total, expected_area, 1e-6);
}

// An OBJ of one face through `corners` (z = 0), in their order.
std::string face_obj(const std::vector<glm::dvec2>& corners) {
    std::string text, face = "f";
    char line[96];
    for (size_t i = 0; i < corners.size(); ++i) {
        std::snprintf(line, sizeof line, "v %.9g %.9g 0\n", corners[i].x, corners[i].y);
        text += line;
        face += " " + std::to_string(i + 1);
    }
    return text + face + "\n";
}

// The shoelace area of the face's outline as loaded (its first `corners` positions, in order), which
// its triangles must cover: rounding to float, and tinyobjloader's parser (a few corners come out an
// ulp off), move it from the area of the corners as written by up to 1e-5.
double outline_area(const Mesh& mesh, size_t corners) {
    double twice = 0;
    for (size_t i = 0; i < corners; ++i) {
        const glm::dvec3 a = mesh.positions[i], b = mesh.positions[(i + 1) % corners];
        twice += a.x * b.y - b.x * a.y;
    }
    return twice / 2;
}

TEST(Obj, QuadIsTwoCounterClockwiseTrianglesWithoutNormals) {
    const Mesh mesh = load_obj(data("quad_no_normals.obj"));
    EXPECT_EQ(mesh.positions.size(), 4u);
    ASSERT_EQ(mesh.triangle_count(), 2u);
    EXPECT_TRUE(mesh.normals.empty());
    expect_planar_tiling(mesh, 1.0);
    for (uint32_t i : mesh.indices) EXPECT_LT(i, mesh.positions.size());
}

TEST(Obj, ConvexPentagonKeepsAllThreeTriangles) {
    // Shoelace area of the five corners in the file.
    const double x[5] = {-0.409, -0.147, 0.395, 1.121, 1.524}, y[5] = {2.856, 2.306, 2.008, 2.148, 2.655};
    double twice = 0;
    for (int i = 0; i < 5; ++i) twice += x[i] * y[(i + 1) % 5] - x[(i + 1) % 5] * y[i];
    const Mesh mesh = load_obj(data("convex_pentagon.obj"));
    EXPECT_EQ(mesh.triangle_count(), 3u);
    expect_planar_tiling(mesh, twice / 2);
}

TEST(Obj, ConcaveHexagonIsTiledNotCovered) {
    // An L of three unit squares, starting next to its reflex corner: a fan from there folds outside the L.
    const Mesh mesh = load_obj(data("concave_hexagon.obj"));
    EXPECT_EQ(mesh.triangle_count(), 4u);
    expect_planar_tiling(mesh, 3.0);
}

TEST(Obj, ConcaveQuadAvoidsTheTriangleHoldingItsReflexCorner) {
    const Mesh mesh = load_obj(data("concave_quad.obj"));
    EXPECT_EQ(mesh.triangle_count(), 2u);
    expect_planar_tiling(mesh, 1.0);
}

// A thick spiral of 600 corners, listed from the middle of its outer arm: its only ears at first are
// its two ends, far from the first corner, and each cut makes the next ear beside it. All of it tiled.
TEST(Obj, SpiralFaceIsTiledWhole) {
    const int half = 300;
    std::vector<glm::dvec2> outer, inner;
    for (int i = 0; i < half; ++i) {
        const double t = 5 * 2 * M_PI * i / (half - 1), r = 1 + t;
        outer.push_back((r + 0.5) * glm::dvec2(std::cos(t), std::sin(t)));
        inner.push_back(r * glm::dvec2(std::cos(t), std::sin(t)));
    }
    std::vector<glm::dvec2> corners(outer.begin() + half / 2, outer.end());
    corners.insert(corners.end(), inner.rbegin(), inner.rend());
    corners.insert(corners.end(), outer.begin(), outer.begin() + half / 2);
    const Mesh mesh = parse_obj(face_obj(corners), "spiral.obj");
    ASSERT_EQ(mesh.positions.size(), corners.size());
    const double area = outline_area(mesh, corners.size());
    ASSERT_GT(area, 0) << "the corners should run counter-clockwise";
    EXPECT_EQ(mesh.triangle_count(), corners.size() - 2);
    expect_planar_tiling(mesh, area);
}

// A convex face is the fan from its first corner, whatever its size (its corners are never tested
// against its ears, having no reflex corner among them).
TEST(Obj, ConvexFaceIsTheFanFromItsFirstCorner) {
    const int n = 1000;
    std::vector<glm::dvec2> corners;
    for (int i = 0; i < n; ++i) corners.push_back({std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n)});
    const Mesh mesh = parse_obj(face_obj(corners), "circle.obj");
    ASSERT_EQ(mesh.triangle_count(), size_t(n - 2));
    for (uint32_t t = 0; t < n - 2; ++t) {
        EXPECT_EQ(mesh.indices[3 * t], 0u);
        EXPECT_EQ(mesh.indices[3 * t + 1], t + 1);
        EXPECT_EQ(mesh.indices[3 * t + 2], t + 2);
    }
}

// A square with a square hole, joined to it by a slit whose two sides share their corners' positions
// (a "keyhole", as exporters write holes in one face): the ears must keep out of the hole, though the
// corners that block them there are repeated, convex, copies of others.
TEST(Obj, KeyholeFaceTilesAroundItsHole) {
    const std::vector<glm::dvec2> corners{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 2}, {1, 2}, {1, 3}, {3, 3},
                                          {3, 1}, {1, 1}, {1, 2}, {0, 2}};
    const Mesh mesh = parse_obj(face_obj(corners), "keyhole.obj");
    EXPECT_EQ(mesh.triangle_count(), corners.size() - 2);
    expect_planar_tiling(mesh, 16.0 - 4.0);
}

// A star of 2000 corners, every other one reflex.
TEST(Obj, StarFaceIsTiledWhole) {
    const int n = 2000;
    std::vector<glm::dvec2> corners;
    for (int i = 0; i < n; ++i) {
        const double r = i % 2 ? 0.9 : 1.0, t = 2 * M_PI * i / n;
        corners.push_back(r * glm::dvec2(std::cos(t), std::sin(t)));
    }
    const Mesh mesh = parse_obj(face_obj(corners), "star.obj");
    ASSERT_EQ(mesh.positions.size(), corners.size());
    EXPECT_EQ(mesh.triangle_count(), corners.size() - 2);
    expect_planar_tiling(mesh, outline_area(mesh, corners.size()));
}

TEST(Obj, NormalsAreLoadedPerPositionNormalPair) {
    const Mesh mesh = load_obj(data("tetra_normals.obj"));
    EXPECT_EQ(mesh.triangle_count(), 4u);
    EXPECT_EQ(mesh.positions.size(), 12u);  // 4 faces x 3 corners, each its own (position, normal) pair
    ASSERT_EQ(mesh.normals.size(), 12u);
    // Normals come in unit length, and each face's corners carry its outward face normal.
    for (size_t t = 0; t < 4; ++t) {
        const uint32_t* i = &mesh.indices[3 * t];
        const glm::vec3 fn = face_normal(mesh.positions[i[0]], mesh.positions[i[1]], mesh.positions[i[2]]);
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(glm::length(mesh.normals[i[k]]), 1.0f, 1e-6f);
            EXPECT_LT(glm::length(mesh.normals[i[k]] - fn), 1e-6f) << "triangle " << t;
        }
    }
}

TEST(Obj, AnyCornerWithoutANormalLeavesNormalsEmpty) {
    const Mesh mesh = load_obj(data("partial_normals.obj"));
    EXPECT_EQ(mesh.triangle_count(), 2u);
    EXPECT_EQ(mesh.positions.size(), 4u);  // keyed by position alone then
    EXPECT_TRUE(mesh.normals.empty());
}

TEST(Obj, ZeroLengthNormalLeavesNormalsEmpty) {
    const Mesh mesh = load_obj(data("zero_normal.obj"));
    EXPECT_EQ(mesh.triangle_count(), 1u);
    EXPECT_TRUE(mesh.normals.empty());
}

TEST(Obj, ShapesAreMergedAndRelativeIndicesResolved) {
    const Mesh mesh = load_obj(data("two_shapes.obj"));
    ASSERT_EQ(mesh.triangle_count(), 2u);
    EXPECT_TRUE(mesh.normals.empty());
    const glm::vec3 second[3] = {{0, 0, 1}, {0, 1, 1}, {0, 0, 2}};
    for (int k = 0; k < 3; ++k) EXPECT_EQ(mesh.positions[mesh.indices[3 + k]], second[k]);
    EXPECT_EQ(mesh.positions[mesh.indices[1]], glm::vec3(1, 0, 0));
}

TEST(Obj, MissingMaterialLibraryIsNoError) {
    const Mesh mesh = load_obj(data("missing_material.obj"));
    EXPECT_EQ(mesh.triangle_count(), 1u);
}

TEST(Obj, OutOfRangeIndicesNameFileAndLine) {
    expect_error("bad_index.obj", "bad_index.obj:6: vertex index out of range in '5'");
    expect_error("negative_overflow_index.obj", "negative_overflow_index.obj:4:");
    expect_error("negative_overflow_index.obj", "'-4'");
    expect_error("negative_overflow_index.obj", "(it counts back past the first vertex)");
    expect_error("bad_normal_index.obj", "bad_normal_index.obj:5: normal index out of range");
    // Line numbers count \r\n as one line end.
    expect_error("crlf_bad_index.obj", "crlf_bad_index.obj:5:");
}

TEST(Obj, NonFiniteOrMalformedNumbersAreErrors) {
    expect_error("nan_coord.obj", "nan_coord.obj:2:");
    expect_error("nan_coord.obj", "not finite");
    expect_error("inf_normal.obj", "inf_normal.obj:4: normal coordinate 'inf' is not finite");
    expect_error("huge_coord.obj", "huge_coord.obj:2:");  // finite in double, infinite as a float
    expect_error("huge_coord.obj", "too large for a float");
    expect_error("word_coord.obj", "word_coord.obj:2:");
    expect_error("word_coord.obj", "not a number");
}

TEST(Obj, ShortFacesAndEmptyFilesAreErrors) {
    expect_error("two_vertex_face.obj", "two_vertex_face.obj:5: face needs at least 3 vertices, has 2");
    expect_error("no_faces.obj", "no triangles");
    expect_error("zero_index.obj", "zero_index.obj:4: face corner '0' has index 0");
}

// The message parse_obj gives for `text`, read as if from a file named "t.obj".
std::string parse_error(const std::string& text) {
    try {
        parse_obj(text, "t.obj");
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "parsed, but should not: " << text;
    return "";
}

// Each of these once loaded as a triangle of other vertices than the file names: tinyobjloader reads
// "1a" as 1, wraps 2^32 + 3 to 3, and leaves an out-of-range texture coordinate alone.
TEST(Obj, FaceCornersThatAreNotIndicesAreErrors) {
    const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n";
    EXPECT_EQ(parse_error(v + "f 1a 2 3\n"), "t.obj:5: face corner '1a' is not made of integers");
    EXPECT_EQ(parse_error(v + "f 1 2 4294967299\n"), "t.obj:5: face corner '4294967299' has an index too large for any file");
    EXPECT_EQ(parse_error(v + "f 1 2 -4294967295\n"), "t.obj:5: face corner '-4294967295' has an index too large for any file");
    EXPECT_EQ(parse_error(v + "f /1 2 3\n"), "t.obj:5: face corner '/1' has no vertex index");
    EXPECT_EQ(parse_error(v + "f 1/1/1/1 2 3\n"), "t.obj:5: face corner '1/1/1/1' has more than three indices (v/vt/vn)");
    EXPECT_EQ(parse_error(v + "f 1// 2 3\n"), "t.obj:5: face corner '1//' has an empty normal index");
    EXPECT_EQ(parse_error(v + "f 1/ 2 3\n"), "t.obj:5: face corner '1/' has an empty texture coordinate index");
    EXPECT_EQ(parse_error(v + "f 1/1 2/1 3/2\n"),
              "t.obj:5: texture coordinate index out of range in '3/2' (the file has 1 texture coordinate)");
    // A relative index counts back from what was read before its line: one normal so far, so -2 is
    // out of range, though the file has two by its end (this once read as a corner without a normal).
    EXPECT_EQ(parse_error(v + "vn 0 0 1\nf 1//1 2//1 3//-2\nvn 0 0 1\n"),
              "t.obj:6: normal index out of range in '3//-2' (it counts back past the first normal)");
    // The forms that are right still load, relative indices and an empty texture slot included.
    EXPECT_EQ(parse_obj(v + "f 1/1 2/-1 -1/1\n", "t.obj").triangle_count(), 1u);
    EXPECT_EQ(parse_obj(v + "vn 0 0 1\nf 1//1 2/1/1 3//-1\n", "t.obj").normals.size(), 3u);
}

// Coordinates are checked as tinyobjloader reads them: decimal. strtod, which the check once used, also
// reads hexadecimal, which tinyobjloader reads as 0, so the first file drew its second vertex at the
// origin.
TEST(Obj, CoordinatesAreDecimalNumbers) {
    EXPECT_EQ(parse_error("v 0 0 0\nv 0x1p1 0 0\nv 0 2 0\nf 1 2 3\n"), "t.obj:2: vertex coordinate '0x1p1' is not a number");
    EXPECT_EQ(parse_error("v 0 0 0\nv +-1 0 0\nv 0 2 0\nf 1 2 3\n"), "t.obj:2: vertex coordinate '+-1' is not a number");
    // strtod skips a leading form feed as white space; tinyobjloader reads the word as 0.
    EXPECT_EQ(parse_error("v 0 0 0\nv \f2 0 0\nv 0 2 0\nf 1 2 3\n"), "t.obj:2: vertex coordinate '\f2' is not a number");
    EXPECT_EQ(parse_error("v 0 0 0\nv 1 0 0\nv 0 1 1e400\nf 1 2 3\n"), "t.obj:3: vertex coordinate '1e400' is not finite");
    // The decimal forms load, with their values: signs, a point at either end, exponents, and a number
    // too small for a double, which is 0. Indices may carry a '+' as well.
    const Mesh mesh = parse_obj("v +1 -.5 5.\nv 1e0 2E-1 +.25e+1\nv 1e-400 0 -0\nf +1 2 +3\n", "t.obj");
    ASSERT_EQ(mesh.positions.size(), 3u);
    const glm::vec3 expected[3] = {{1, -0.5f, 5}, {1, 0.2f, 2.5f}, {0, 0, 0}};
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(mesh.positions[i][k], expected[i][k]) << "vertex " << i << ", coordinate " << k;
}

// A UTF-8 byte order mark once hid the first vertex from both readers: "vertex index out of range".
TEST(Obj, ByteOrderMarkIsSkipped) {
    const Mesh mesh = parse_obj("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj");
    ASSERT_EQ(mesh.triangle_count(), 1u);
    EXPECT_EQ(mesh.positions[0], glm::vec3(0, 0, 0));
    EXPECT_EQ(mesh.positions[1], glm::vec3(1, 0, 0));
    // Line numbers still count from the first line, the mark's.
    EXPECT_EQ(parse_error("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nf 1 2 3\n"), "t.obj:3: vertex index out of range in '3' (the file has 2 vertices)");
}

// `ascii` as UTF-16 or UTF-32 (each character's code in `width` bytes, in the byte order asked for),
// after the byte order mark where `mark` is set.
std::string widened(const std::string& ascii, size_t width, bool big_endian, bool mark) {
    std::string out;
    const auto put = [&](uint32_t code) {
        for (size_t i = 0; i < width; ++i) {
            const size_t shift = 8 * (big_endian ? width - 1 - i : i);
            out += char((code >> shift) & 0xFF);
        }
    };
    if (mark) put(0xFEFF);
    for (char c : ascii) put(uint32_t(static_cast<unsigned char>(c)));
    return out;
}

// Read as bytes, a UTF-16 or UTF-32 file is NULs between its characters, which both readers take for
// line ends: it once loaded as a file without faces, "no triangles (the file has no faces)".
TEST(Obj, WideEncodingsAreNamed) {
    const std::string triangle = "# a triangle\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const struct { size_t width; bool big_endian; const char* name; } encodings[] = {
        {2, true, "UTF-16BE"}, {2, false, "UTF-16LE"}, {4, true, "UTF-32BE"}, {4, false, "UTF-32LE"}};
    for (const auto& e : encodings)
        for (bool mark : {true, false})
            EXPECT_EQ(parse_error(widened(triangle, e.width, e.big_endian, mark)),
                      std::string("t.obj: is ") + e.name + " text, not ASCII or UTF-8 as an OBJ file must be (iconv -f " + e.name +
                          " -t UTF-8 converts it)")
                << e.name << (mark ? " with" : " without") << " a byte order mark";
    // ASCII and UTF-8 text still load, with non-ASCII bytes in a comment or a name, and so does a
    // file whose first bytes only look like a mark's or a wide character's to a looser test.
    EXPECT_EQ(parse_obj("# caf\xC3\xA9\n" + triangle, "t.obj").triangle_count(), 1u);
    EXPECT_EQ(parse_obj("o caf\xE9\n" + triangle, "t.obj").triangle_count(), 1u);  // Latin-1: harmless beside faces
    EXPECT_EQ(parse_obj("\xFE" + triangle, "t.obj").triangle_count(), 1u);
    EXPECT_EQ(parse_obj("v\t0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj").triangle_count(), 1u);
}

// Without a face, bytes that are not text mean that the file is likely no OBJ file at all: the first
// such byte and its line are named instead of "no triangles".
TEST(Obj, FacelessFileThatIsNotTextSaysSo) {
    EXPECT_EQ(parse_error("v 0 0 0\n# caf\xE9\n"), "t.obj:2: byte 0xE9 is not ASCII or UTF-8 text, and the file has no faces: is it an OBJ file?");
    using namespace std::literals;
    EXPECT_EQ(parse_error("v 0 0 0\r\nv 1 0 0\rbin\0ary\n"s),
              "t.obj:3: byte 0x00 is not ASCII or UTF-8 text, and the file has no faces: is it an OBJ file?");
    // Malformed UTF-8: a lead byte without its continuation, an overlong form, a surrogate, past
    // U+10FFFF, a sequence cut short.
    for (const char* bad : {"\xC3(", "\xC0\x80", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x82"})
        EXPECT_EQ(parse_error(std::string("# ") + bad + "\n").rfind("t.obj:1: byte 0x", 0), 0u) << bad;
    // Valid UTF-8 of every length without a face is only a file without faces.
    EXPECT_EQ(parse_error("# \xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 \xF4\x8F\xBF\xBF\n"), "t.obj: no triangles (the file has no faces)");
    EXPECT_EQ(parse_error(""), "t.obj: no triangles (the file has no faces)");
}

TEST(Obj, MissingFileOrDirectoryIsAnError) {
    const fs::path missing = data("no_such_file.obj");
    const std::string message = load_error(missing);
    EXPECT_EQ(message.rfind(missing.string() + ":", 0), 0u) << message;
    expect_contains(message, "no such file");

    const std::string directory = load_error(data_dir());
    EXPECT_EQ(directory.rfind(data_dir().string() + ":", 0), 0u) << directory;
    expect_contains(directory, "directory");
}

TEST(Obj, UnreadableFileIsAnError) {
    if (geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
    const fs::path path = fs::temp_directory_path() / ("shadelab_unreadable_" + std::to_string(getpid()) + ".obj");
    std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    fs::permissions(path, fs::perms::none);
    const std::string message = load_error(path);
    fs::remove(path);
    EXPECT_EQ(message.rfind(path.string() + ":", 0), 0u) << message;
    expect_contains(message, "cannot open");
}

TEST(Obj, MessageUsesThePathAsGiven) {
    // A relative path stays relative in the message, so users see what they typed.
    const fs::path relative = fs::path("some_folder") / "model.obj";
    const std::string message = load_error(relative);
    EXPECT_EQ(message.rfind(relative.string() + ": ", 0), 0u) << message;
}

} // namespace
} // namespace shadelab
