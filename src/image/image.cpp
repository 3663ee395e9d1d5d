#include "image/image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <zlib.h>

#include "util/error.h"
#include "util/files.h"
#include "util/scope.h"

namespace {

// stb_image_write is compiled here, static, rather than taken from Debian's libstb.so, so that its PNG
// writer deflates with zlib instead of its own compressor: for the default scene's 512x512 render, zlib
// at level 1 takes 7 ms (82,876 bytes) where stb's deflate at level 2 took 10.6-14.5 ms (89,556 bytes).
// The STBIW_ZLIB_COMPRESS contract: a malloc'd zlib stream (stb frees it), or null on failure, which
// stb reports as a failed write.
unsigned char* zlib_compress(unsigned char* data, int length, int* out_length, int quality) {
    uLongf size = compressBound(uLong(length));
    auto* out = static_cast<unsigned char*>(std::malloc(size));
    if (!out) return nullptr;
    if (compress2(out, &size, data, uLong(length), quality) != Z_OK) {
        std::free(out);
        return nullptr;
    }
    *out_length = int(size);
    return out;
}

} // namespace

#define STBIW_ZLIB_COMPRESS zlib_compress
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace shadelab {

uint8_t encode_channel(float value, Encoding encoding) {
    if (!std::isfinite(value)) return 0;
    double v = std::clamp(double(value), 0.0, 1.0);
    if (encoding == Encoding::Srgb) v = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
    // round(255 v), halves away from zero, without std::lround's call (3.6 ns a channel, a third of
    // the encoding): v >= 0, and 255 v + 0.5 is exact in double for a float v, so truncation is floor.
    return uint8_t(255.0 * v + 0.5);
}

FloatRows rows_of(const ImageF& image) {
    return {reinterpret_cast<const char*>(image.pixels.data()), size_t(image.width) * sizeof(glm::vec4), image.width, image.height};
}

std::vector<uint8_t> encode_rgba8(const FloatRows& image, Encoding encoding) {
    std::vector<uint8_t> out(size_t(image.width) * size_t(image.height) * 4);
    uint8_t* o = out.data();
    for (int y = 0; y < image.height; ++y) {
        for (const glm::vec4* p = image.row(y); p != image.row(y) + image.width; ++p) {
            *o++ = encode_channel(p->r, encoding);
            *o++ = encode_channel(p->g, encoding);
            *o++ = encode_channel(p->b, encoding);
            *o++ = encode_channel(p->a, Encoding::Linear);  // alpha is coverage, never gamma-encoded
        }
    }
    return out;
}

void write_png(const std::filesystem::path& path, const std::vector<uint8_t>& rgba8, int width, int height) {
    // No PNG row filter: on renders (flat background, smooth shading) it compresses better than stb's
    // per-row choice among all five and takes half the time. zlib's fastest level (above):
    // the default scene at 512x512 took 32.3 ms and 97,950 bytes with stb's defaults, 7 ms and 82,876 here.
    stbi_write_force_png_filter = 0;
    stbi_write_png_compression_level = 1;
    // Encoded in memory and written by write_bytes, not by stbi_write_png, which ignores what fwrite and
    // fclose return: a full disk left a truncated PNG behind an exit status of 0.
    int size = 0;
    unsigned char* png = stbi_write_png_to_mem(rgba8.data(), width * 4, width, height, 4, &size);
    if (!png) throw EnvironmentError(path.string() + ": cannot encode PNG (out of memory)");
    const AtScopeEnd release{[png] { STBIW_FREE(png); }};
    write_bytes(path, png, size_t(size), "PNG");
}

int64_t count_nonfinite(const FloatRows& image) {
    int64_t n = 0;
    for (int y = 0; y < image.height; ++y)
        for (const glm::vec4* p = image.row(y); p != image.row(y) + image.width; ++p)
            if (!std::isfinite(p->r) || !std::isfinite(p->g) || !std::isfinite(p->b) || !std::isfinite(p->a)) ++n;
    return n;
}

} // namespace shadelab
