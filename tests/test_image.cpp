// 8-bit encodings of linear intensities, and non-finite pixel counts.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "image/image.h"

namespace shadelab {
namespace {

TEST(Image, LinearEncodingIsRound255I) {
    EXPECT_EQ(encode_channel(0.5f, Encoding::Linear), 128);  // 127.5 rounds up
    EXPECT_EQ(encode_channel(0.8f, Encoding::Linear), 204);
    EXPECT_EQ(encode_channel(0.2f, Encoding::Linear), 51);
    EXPECT_EQ(encode_channel(1.7f, Encoding::Linear), 255);
    EXPECT_EQ(encode_channel(-0.2f, Encoding::Linear), 0);
    EXPECT_EQ(encode_channel(std::numeric_limits<float>::quiet_NaN(), Encoding::Linear), 0);
}

// The encoder rounds without std::lround; at every boundary between two codes (the float nearest
// (k + 0.5) / 255 and its neighbours on both sides) it must still agree with lround(255 v).
TEST(Image, LinearEncodingRoundsAsLroundAtEveryBoundary) {
    for (int k = 0; k < 255; ++k) {
        float v = float((k + 0.5) / 255.0);
        for (int step = 0; step < 3; ++step) v = std::nextafter(v, 0.0f);
        for (int i = 0; i < 7; ++i, v = std::nextafter(v, 1.0f))
            ASSERT_EQ(encode_channel(v, Encoding::Linear), std::lround(255.0 * double(v))) << "k " << k << " v " << v;
    }
    EXPECT_EQ(encode_channel(std::numeric_limits<float>::denorm_min(), Encoding::Linear), 0);
    EXPECT_EQ(encode_channel(std::numeric_limits<float>::infinity(), Encoding::Linear), 0);  // non-finite
}

TEST(Image, SrgbEncodingFollowsTheStandardCurve) {
    EXPECT_EQ(encode_channel(0.0f, Encoding::Srgb), 0);
    EXPECT_EQ(encode_channel(1.0f, Encoding::Srgb), 255);
    EXPECT_EQ(encode_channel(0.5f, Encoding::Srgb), 188);  // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354
    EXPECT_EQ(encode_channel(0.002f, Encoding::Srgb), 7);  // linear segment: 12.92 * 0.002 * 255 = 6.59
}

TEST(Image, CountsNonFinitePixels) {
    ImageF img(3, 2, glm::vec4(0.5f));
    EXPECT_EQ(count_nonfinite(img), 0);
    img.at(1, 0).g = std::numeric_limits<float>::quiet_NaN();
    img.at(2, 1).a = std::numeric_limits<float>::infinity();
    EXPECT_EQ(count_nonfinite(img), 2);
}

TEST(Image, RowZeroIsTheTop) {
    ImageF img(2, 2);
    img.at(1, 0) = glm::vec4(1, 0, 0, 1);
    std::vector<uint8_t> bytes = encode_rgba8(img, Encoding::Linear);
    EXPECT_EQ(bytes[4], 255);  // pixel (1, 0) is the second pixel of the first row
}

TEST(Image, PaddedRowsReadOnlyTheirPixels) {
    // 3 x 2 pixels in rows of 5 (as a mapped render target pads them), the padding NaN: it must not be
    // counted or encoded, and each row's pixels land where the packed image's do.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<glm::vec4> memory(5 * 2, glm::vec4(nan));
    const glm::vec4 pixels[2][3] = {{{0.2f, 0.5f, 0.8f, 1}, {1.7f, -1, 0, 1}, {0, nan, 0, 1}},
                                    {{0.5f, 0.5f, 0.5f, 1}, {1, 1, 1, 0}, {0.25f, 0.75f, 0, 1}}};
    ImageF packed(3, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) packed.at(x, y) = memory[size_t(5 * y + x)] = pixels[y][x];
    const FloatRows padded{reinterpret_cast<const char*>(memory.data()), 5 * sizeof(glm::vec4), 3, 2};
    EXPECT_EQ(count_nonfinite(padded), 1);
    for (Encoding e : {Encoding::Linear, Encoding::Srgb}) EXPECT_EQ(encode_rgba8(padded, e), encode_rgba8(packed, e));
    const std::vector<uint8_t> bytes = encode_rgba8(padded, Encoding::Linear);
    ASSERT_EQ(bytes.size(), 3u * 2u * 4u);
    EXPECT_EQ(std::vector<uint8_t>(bytes.begin() + 12, bytes.begin() + 16), (std::vector<uint8_t>{128, 128, 128, 255}));
}

} // namespace
} // namespace shadelab
