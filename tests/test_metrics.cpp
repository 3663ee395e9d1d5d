// The comparison metrics on synthetic images whose answers are known by hand.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "image/metrics.h"
#include "shared.h"

namespace shadelab {
namespace {

ImageF filled(int w, int h, float v) { return ImageF(w, h, glm::vec4(v, v, v, 1)); }
Coverage all(int w, int h) { return Coverage(size_t(w) * size_t(h), 1); }

TEST(Metrics, IdenticalImagesHaveNoError) {
    const ImageF a = filled(8, 8, 0.3f);
    const ErrorMetrics m = compare_images(a, all(8, 8), a, all(8, 8));
    EXPECT_EQ(m.compared, 64);
    EXPECT_EQ(m.coverage_mismatch, 0);
    EXPECT_EQ(m.rmse, 0);
    EXPECT_EQ(m.psnr, 999);
    EXPECT_EQ(m.max_err, 0);
    EXPECT_EQ(m.over_2, 0);
}

TEST(Metrics, UniformOffsetGivesThatOffsetEverywhere) {
    // Every channel of every pixel is 0.1 off: RMSE = max = p99 = 0.1, PSNR = 20 dB.
    const ErrorMetrics m = compare_images(filled(10, 10, 0.6f), all(10, 10), filled(10, 10, 0.5f), all(10, 10));
    EXPECT_NEAR(m.rmse, 0.1, 1e-6);
    EXPECT_NEAR(m.psnr, 20.0, 1e-4);
    EXPECT_NEAR(m.max_err, 0.1, 1e-6);
    EXPECT_NEAR(m.p99_err, 0.1, 1e-6);
    EXPECT_EQ(m.over_2, 1.0);
    EXPECT_EQ(m.over_8, 1.0);
}

TEST(Metrics, OneChannelOfOnePixel) {
    // 100 pixels, one has red 0.3 off: RMSE = sqrt(0.09 / 300), max 0.3, p99 = 0 (99 of 100 are exact).
    ImageF a = filled(10, 10, 0.5f);
    const ImageF b = a;
    a.at(3, 4).r = 0.8f;
    const ErrorMetrics m = compare_images(a, all(10, 10), b, all(10, 10));
    EXPECT_NEAR(m.rmse, std::sqrt(0.09 / 300.0), 1e-6);
    EXPECT_NEAR(m.max_err, 0.3, 1e-6);
    EXPECT_EQ(m.p99_err, 0);
    EXPECT_NEAR(m.over_2, 0.01, 1e-12);
    EXPECT_NEAR(m.over_8, 0.01, 1e-12);
}

TEST(Metrics, ThresholdsAndPercentile) {
    // 100 pixels: 90 exact, 5 off by 3/255, 5 off by 10/255. over_2 = 10%, over_8 = 5%, p99 = 10/255.
    ImageF a = filled(10, 10, 0.5f);
    const ImageF b = a;
    for (int i = 0; i < 5; ++i) a.at(i, 0) = glm::vec4(glm::vec3(0.5f + 3.0f / 255.0f), 1);
    for (int i = 0; i < 5; ++i) a.at(i, 1) = glm::vec4(glm::vec3(0.5f + 10.0f / 255.0f), 1);
    const ErrorMetrics m = compare_images(a, all(10, 10), b, all(10, 10));
    EXPECT_NEAR(m.over_2, 0.10, 1e-12);
    EXPECT_NEAR(m.over_8, 0.05, 1e-12);
    EXPECT_NEAR(m.p99_err, 10.0 / 255.0, 1e-6);
    // Exactly 2/255 is not over 2/255.
    ImageF c = b;
    c.at(0, 0) = glm::vec4(glm::vec3(0.5f + 2.0f / 255.0f), 1);
    EXPECT_EQ(compare_images(c, all(10, 10), b, all(10, 10)).over_2, 0);
}

TEST(Metrics, CoverageMismatchIsCountedApartFromColour) {
    // The image covers one pixel more than the reference, and that pixel is far off: it is a mismatch,
    // not colour error.
    ImageF a = filled(4, 4, 0.5f);
    const ImageF b = filled(4, 4, 0.5f);
    a.at(0, 0) = glm::vec4(1, 1, 1, 1);
    Coverage ca = all(4, 4), cb = all(4, 4);
    cb[0] = 0;
    ca[15] = 0;
    cb[15] = 0;  // covered by neither: ignored
    const ErrorMetrics m = compare_images(a, ca, b, cb);
    EXPECT_EQ(m.coverage_mismatch, 1);
    EXPECT_EQ(m.compared, 14);
    EXPECT_EQ(m.rmse, 0);
}

TEST(Metrics, NonFinitePixelsAreCountedAndWeighAsTheWholeRange) {
    // 100 pixels: one NaN in the image, one Inf in the reference. Each is error 1 in all three channels,
    // the rest exact: RMSE = sqrt(2 * 3 / 300), max 1, p99 = 1 (the 99th smallest of 98 zeros and two ones).
    ImageF a = filled(10, 10, 0.5f), b = filled(10, 10, 0.5f);
    a.at(3, 4).g = std::nanf("");
    b.at(7, 1).b = INFINITY;
    const ErrorMetrics m = compare_images(a, all(10, 10), b, all(10, 10));
    EXPECT_EQ(m.nonfinite, 2);
    EXPECT_EQ(m.compared, 100);
    EXPECT_NEAR(m.rmse, std::sqrt(6.0 / 300.0), 1e-12);
    EXPECT_NEAR(m.psnr, 20.0 * std::log10(1.0 / std::sqrt(6.0 / 300.0)), 1e-9);
    EXPECT_EQ(m.max_err, 1.0);
    EXPECT_EQ(m.p99_err, 1.0);
    EXPECT_NEAR(m.over_8, 0.02, 1e-12);
    // Not covered by the image: neither compared nor counted.
    Coverage c = all(10, 10);
    c[4 * 10 + 3] = 0;
    EXPECT_EQ(compare_images(a, c, b, all(10, 10)).nonfinite, 1);
}

TEST(Metrics, HighlightPeakAndCentroid) {
    // A 3x1 bar at row 5, columns 2..4, intensities 0.5, 1.0, 0.5, plus a dim pixel below half the peak.
    ImageF s = filled(10, 10, 0.0f);
    s.at(2, 5) = glm::vec4(0.5f, 0.5f, 0.5f, 1);
    s.at(3, 5) = glm::vec4(1, 1, 1, 1);
    s.at(4, 5) = glm::vec4(0.5f, 0.2f, 0.1f, 1);  // intensity is the largest channel
    s.at(8, 8) = glm::vec4(0.4f, 0.4f, 0.4f, 1);
    const Highlight h = find_highlight(s, all(10, 10));
    EXPECT_EQ(h.peak, 1.0);
    EXPECT_EQ(h.pixels, 3);
    EXPECT_NEAR(h.centroid.x, 3.5, 1e-12);
    EXPECT_NEAR(h.centroid.y, 5.5, 1e-12);
    // Shift the bar right by two pixels and dim the peak: the errors say so.
    ImageF t = filled(10, 10, 0.0f);
    t.at(4, 5) = glm::vec4(0.4f, 0.4f, 0.4f, 1);
    t.at(5, 5) = glm::vec4(0.8f, 0.8f, 0.8f, 1);
    t.at(6, 5) = glm::vec4(0.4f, 0.4f, 0.4f, 1);
    const Highlight g = find_highlight(t, all(10, 10));
    EXPECT_NEAR(peak_error(g, h), 0.2, 1e-6);
    EXPECT_NEAR(centroid_distance(g, h), 2.0, 1e-6);
    // Uncovered pixels do not count.
    Coverage c = all(10, 10);
    c[5 * 10 + 3] = 0;
    EXPECT_EQ(find_highlight(s, c).peak, 0.5);
}

TEST(Metrics, NoHighlight) {
    const Highlight h = find_highlight(filled(4, 4, 0.0f), all(4, 4));
    EXPECT_EQ(h.peak, 0);
    EXPECT_EQ(h.pixels, 0);
    EXPECT_EQ(centroid_distance(h, h), 0);
}

TEST(Metrics, HeatMapColours) {
    ImageF a = filled(3, 1, 0.5f);
    const ImageF b = filled(3, 1, 0.5f);
    a.at(1, 0) = glm::vec4(0.6f, 0.5f, 0.5f, 1);  // error 0.1: full scale, white
    Coverage ca = all(3, 1), cb = all(3, 1);
    cb[2] = 0;
    const ImageF h = heat_map(a, ca, b, cb, 0.1);
    EXPECT_EQ(h.at(0, 0), glm::vec4(0, 0, 0, 1));
    EXPECT_NEAR(h.at(1, 0).b, 1.0f, 1e-5);
    EXPECT_EQ(h.at(2, 0), glm::vec4(0.2f, 0.4f, 1.0f, 1));
    a.at(0, 0).r = std::nanf("");  // NaN is off the scale: magenta
    EXPECT_EQ(heat_map(a, ca, b, cb, 0.1).at(0, 0), glm::vec4(1, 0, 1, 1));
}

TEST(Metrics, APixelsErrorIsTakenInFloat32) {
    // The difference of the floats, not of their doubles: 0.5f + 2/255 rounds, and that rounding is the error.
    const glm::vec4 a(0.5f + 2.0f / 255.0f, 0.5f, 0.5f, 1), b(0.5f, 0.5f, 0.5f, 1);
    EXPECT_EQ(pixel_error(a, b).e, (0.5f + 2.0f / 255.0f) - 0.5f);
    EXPECT_FALSE(pixel_error(a, b).e > kOver2);
    // A subnormal input or difference counts as 0, as a device may flush it.
    const float subnormal = std::numeric_limits<float>::denorm_min() * 1000;
    EXPECT_EQ(pixel_error(glm::vec4(subnormal, 0, 0, 1), glm::vec4(0, 0, 0, 1)).e, 0);
    const float smallest = std::numeric_limits<float>::min();
    EXPECT_EQ(pixel_error(glm::vec4(1.5f * smallest, 0, 0, 1), glm::vec4(smallest, 0, 0, 1)).e, 0);
    EXPECT_EQ(pixel_error(glm::vec4(1.5f * smallest, 0, 0, 1), glm::vec4(subnormal, 0, 0, 1)).e, 1.5f * smallest);
    // A difference past FLT_MAX is FLT_MAX, not infinity; a NaN or Inf pixel weighs 1 in each channel.
    EXPECT_EQ(pixel_error(glm::vec4(3e38f, 0, 0, 1), glm::vec4(-3e38f, 0, 0, 1)).e, std::numeric_limits<float>::max());
    const PixelError bad = pixel_error(glm::vec4(0, INFINITY, 0, 1), glm::vec4(0.5f));
    EXPECT_TRUE(bad.nonfinite);
    EXPECT_EQ(bad.d, glm::vec3(1));
    EXPECT_EQ(bad.e, 1);
    // Alpha is no colour.
    EXPECT_EQ(pixel_error(glm::vec4(0.5f, 0.5f, 0.5f, std::nanf("")), glm::vec4(0.5f)).e, 0);
}

TEST(Metrics, IntensityIsTheLargestFiniteChannelAtLeast0) {
    EXPECT_EQ(intensity(glm::vec4(0.25f, 0.75f, 0.5f, 1)), 0.75f);
    EXPECT_EQ(intensity(glm::vec4(-0.25f, -0.75f, -0.5f, 1)), 0);
    EXPECT_EQ(intensity(glm::vec4(0.9f, std::nanf(""), 0.5f, 1)), 0);
    EXPECT_EQ(intensity(glm::vec4(0.9f, 0.2f, INFINITY, 1)), 0);
}

TEST(Metrics, HighlightCutAtExactlyHalfThePeak) {
    // 0.45 is exactly half of 0.9f in float; the step below it is not in the highlight.
    ImageF s = filled(4, 1, 0.0f);
    s.at(0, 0) = glm::vec4(0.9f);
    s.at(1, 0) = glm::vec4(0.45f);
    s.at(2, 0) = glm::vec4(std::nextafter(0.45f, 0.0f));
    const Highlight h = find_highlight(s, all(4, 1));
    EXPECT_EQ(h.pixels, 2);
    EXPECT_NEAR(h.centroid.x, (0.9 * 0.5 + 0.45 * 1.5) / 1.35, 1e-6);
}

TEST(Metrics, ErrorBinsByHand) {
    EXPECT_EQ(error_bin(0), 0);
    EXPECT_EQ(error_bin(1e-6f), 1);
    EXPECT_EQ(error_bin(std::ldexp(1.0f, -16)), 2);
    EXPECT_EQ(error_bin(std::ldexp(1.0f, -16) * (1 + 1.0f / 128)), 3);
    EXPECT_EQ(error_bin(0.5f), 2 + 15 * 128);
    EXPECT_EQ(error_bin(1.0f), 2 + 16 * 128);
    EXPECT_EQ(error_bin(std::nextafter(2.0f, 0.0f)), 2 + 17 * 128 - 1);
    EXPECT_EQ(error_bin(2.0f), SHADELAB_ERROR_BINS - 1);
    EXPECT_EQ(error_bin(std::numeric_limits<float>::max()), SHADELAB_ERROR_BINS - 1);
    EXPECT_EQ(error_bin_range(2 + 16 * 128).low, 1.0);
    EXPECT_EQ(error_bin_range(2 + 16 * 128).high, 1.0 + 1.0 / 128);
    // Every float error lies in its bin's range.
    for (float e = 1e-7f; e < 4.0f; e *= 1.0013f) {
        const BinRange r = error_bin_range(error_bin(e));
        EXPECT_LE(r.low, e);
        EXPECT_LT(e, r.high);
    }
}

TEST(Metrics, P99FromTheHistogramIsTheMiddleOfItsBin) {
    // 100 pixels: 98 exact and 2 off by 1. Nearest rank 99 is 1, in the bin [1, 1 + 1/128).
    ImageF a = filled(10, 10, 0.5f);
    const ImageF b = a;
    a.at(0, 0).r = 1.5f;
    a.at(1, 0).g = -0.5f;
    const ErrorMetrics exact = compare_images(a, all(10, 10), b, all(10, 10));
    const ErrorMetrics binned = error_metrics(exact, error_histogram(a, all(10, 10), b, all(10, 10)));
    EXPECT_EQ(exact.p99_err, 1.0);
    EXPECT_EQ(binned.p99_err, 1.0 + 0.5 / 128);
    EXPECT_EQ(binned.rmse, exact.rmse);
    EXPECT_EQ(binned.over_2, exact.over_2);
    // One pixel off in 100: the 99th is exact, 0 on both.
    a.at(1, 0).g = 0.5f;
    EXPECT_EQ(error_metrics(compare_images(a, all(10, 10), b, all(10, 10)), error_histogram(a, all(10, 10), b, all(10, 10))).p99_err, 0);
    // Past 2 the last bin has no top: max_err stands for it.
    a.at(0, 0).r = 9.5f;
    a.at(1, 0).g = 4.5f;
    const ErrorMetrics big = compare_images(a, all(10, 10), b, all(10, 10));
    EXPECT_EQ(error_metrics(big, error_histogram(a, all(10, 10), b, all(10, 10))).p99_err, 9.0);
}

TEST(Metrics, CoefficientOfVariation) {
    EXPECT_EQ(coefficient_of_variation({2, 2, 2}), 0);
    EXPECT_NEAR(coefficient_of_variation({1, 3}), 0.5, 1e-12);
    EXPECT_EQ(coefficient_of_variation({}), 0);
}

} // namespace
} // namespace shadelab
