// RGBA float images, their 8-bit encodings, and PNG output.
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/glm.hpp>

namespace shadelab {

// Row 0 is the top of the picture. Values are linear intensities, 1.0 = full.
struct ImageF {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> pixels;  // width * height, row-major

    ImageF() = default;
    ImageF(int w, int h, glm::vec4 fill = glm::vec4(0)) : width(w), height(h), pixels(size_t(w) * size_t(h), fill) {}
    glm::vec4& at(int x, int y) { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
    const glm::vec4& at(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
};

// An RGBA float picture where it lies in memory: rows of `width` pixels, `pitch` bytes apart (a mapped
// render target pads its rows; an ImageF's are packed). Borrowed: it owns nothing.
struct FloatRows {
    const char* first = nullptr;
    size_t pitch = 0;
    int width = 0;
    int height = 0;
    const glm::vec4* row(int y) const { return reinterpret_cast<const glm::vec4*>(first + size_t(y) * pitch); }
};
FloatRows rows_of(const ImageF& image);

// linear: round(255 * clamp(I, 0, 1)), the values the lecture computes. srgb: the sRGB transfer
// function first, for display on a monitor.
enum class Encoding { Linear, Srgb };

// One channel in [0,255]; non-finite values encode as 0.
uint8_t encode_channel(float value, Encoding encoding);
std::vector<uint8_t> encode_rgba8(const FloatRows& image, Encoding encoding);
inline std::vector<uint8_t> encode_rgba8(const ImageF& image, Encoding encoding) { return encode_rgba8(rows_of(image), encoding); }

// Writes an 8-bit RGBA PNG. Throws InputError("PATH: cannot write PNG (...)") if the file cannot be
// opened, EnvironmentError("PATH: cannot write PNG: REASON") if writing it fails (util/files.h).
void write_png(const std::filesystem::path& path, const std::vector<uint8_t>& rgba8, int width, int height);
inline void write_png(const std::filesystem::path& path, const ImageF& image, Encoding encoding) {
    write_png(path, encode_rgba8(image, encoding), image.width, image.height);
}

// Pixels with any non-finite channel (NaN or infinity).
int64_t count_nonfinite(const FloatRows& image);
inline int64_t count_nonfinite(const ImageF& image) { return count_nonfinite(rows_of(image)); }

} // namespace shadelab
