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

// linear: round(255 * clamp(I, 0, 1)), the values the lecture computes. srgb: the sRGB transfer
// function first, for display on a monitor.
enum class Encoding { Linear, Srgb };

// One channel in [0,255]; non-finite values encode as 0.
uint8_t encode_channel(float value, Encoding encoding);
std::vector<uint8_t> encode_rgba8(const ImageF& image, Encoding encoding);

// Writes an 8-bit RGBA PNG. Throws InputError("PATH: cannot write PNG") if the file cannot be written.
void write_png(const std::filesystem::path& path, const ImageF& image, Encoding encoding);

// Pixels with any non-finite channel (NaN or infinity).
int64_t count_nonfinite(const ImageF& image);

} // namespace shadelab
