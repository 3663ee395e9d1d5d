// Error metrics between a rendered image and a reference, and the highlight's peak and centroid:
// the accuracy half of `shadelab compare`, kept apart from any GPU code so it is tested on synthetic images.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "image/image.h"

namespace shadelab {

// Per-pixel coverage: 1 where the pixel shows a surface, 0 where it shows the background.
using Coverage = std::vector<uint8_t>;

// Colour error on the pixels both images cover, in linear float units (1.0 = full intensity).
// A pixel's error is the largest absolute difference over R, G and B (pixel_error).
struct ErrorMetrics {
    int64_t compared = 0;           // pixels covered in both images
    int64_t coverage_mismatch = 0;  // pixels covered in exactly one: silhouette differences, not colour error
    int64_t nonfinite = 0;          // compared pixels with a NaN or Inf channel in either image; each counts as
                                    // error 1 (the whole range) in every channel, so the metrics stay finite
    glm::dvec3 sum_sq{0};           // the squared channel differences of the compared pixels, summed per channel
    int64_t over_2_pixels = 0;      // compared pixels with error > kOver2, and > kOver8
    int64_t over_8_pixels = 0;
    double rmse = 0;                // sqrt of the mean squared channel difference over R, G, B of compared pixels
    double psnr = 0;                // 20 log10(1 / rmse), peak 1.0; +inf when rmse is 0 (stored as 999)
    double max_err = 0;             // the largest pixel error
    double p99_err = 0;             // the 99th percentile of pixel errors (nearest rank): exact from
                                    // compare_images, the middle of its histogram bin from the GPU's
                                    // (error_metrics; 0 exactly where that bin holds the errors of 0)
    double over_2 = 0;              // share of compared pixels with error > 2/255
    double over_8 = 0;              // share of compared pixels with error > 8/255
};

// One pixel's error, in float32, the same operations in the same order as shaders/metrics.glsl: a
// NaN or Inf in either pixel makes `nonfinite` and weighs 1 in every channel; else `d` is the absolute
// difference per channel of R, G and B, at most FLT_MAX, and `e` its largest channel. Subnormal
// inputs and differences count as 0, as a device may flush them. So a pixel on the 2/255 line falls
// on the same side of it here as on the GPU.
struct PixelError {
    glm::vec3 d{0};
    float e = 0;
    bool nonfinite = false;
};
PixelError pixel_error(const glm::vec4& image, const glm::vec4& reference);

// The count thresholds, 2/255 and 8/255 with an allowance, so that a difference of exactly k/255 in
// float is not counted as over k/255: a pixel counts where its error is > kOver2 (kOver8).
inline constexpr float kOver2 = float(2.0 / 255.0 + 1e-7);
inline constexpr float kOver8 = float(8.0 / 255.0 + 1e-7);

// The bin of a pixel error (from pixel_error) in the error histogram of shaders/shared.h: bin 0 for 0
// exactly, bin 1 for errors below 2^-16, then 128 bins to an octave up to 2, each 1/128 of its octave
// wide, and the last bin for errors of 2 and more. So a bin is within 1/128 (0.8%) of its errors.
int error_bin(float e);
// Where the errors of `bin` lie: [low, high); 0 and 0 for bin 0, infinity as the last bin's high.
struct BinRange {
    double low = 0, high = 0;
};
BinRange error_bin_range(int bin);
// The histogram of the compared pixels' errors, SHADELAB_ERROR_BINS long: what the GPU's
// metrics_error.comp counts, computed on the CPU.
std::vector<uint32_t> error_histogram(const ImageF& image, const Coverage& image_cov, const ImageF& reference, const Coverage& reference_cov);

// ErrorMetrics from the sums and counts and the error histogram (the GPU's), its p99_err the middle of the
// bin of the nearest-rank 99th percentile: within half a bin (0.4%) of the exact one, 0 where that bin
// is bin 0 (the errors of exactly 0), and max_err where it is the last (errors of 2 and more).
ErrorMetrics error_metrics(ErrorMetrics sums, const std::vector<uint32_t>& histogram);

// `image` and `reference` must have the same size, and so must their coverage masks.
ErrorMetrics compare_images(const ImageF& image, const Coverage& image_cov, const ImageF& reference, const Coverage& reference_cov);

// The highlight of a specular-only image (terms = SHADELAB_TERM_SPECULAR): the peak is the largest
// intensity on covered pixels; the centroid is the intensity-weighted mean position (pixel centres, x
// right, y down) of the covered pixels with intensity >= half the peak.
struct Highlight {
    double peak = 0;
    glm::dvec2 centroid{0, 0};
    int64_t pixels = 0;  // pixels at or above half the peak; 0 when the image has no highlight
};
Highlight find_highlight(const ImageF& specular, const Coverage& coverage);
// A pixel's intensity, as shaders/metrics.glsl computes it: the largest of R, G and B in float32; 0 for a
// pixel with a NaN or Inf channel, or below 0 (so such a pixel is no highlight), and for a subnormal.
float intensity(const glm::vec4& pixel);

// |peak - reference peak|, and the distance between centroids in pixels (0 if either has no highlight).
double peak_error(const Highlight& h, const Highlight& reference);
double centroid_distance(const Highlight& h, const Highlight& reference);

// A picture of the error: black (0) through red and yellow to white (at `full_scale` and above), from
// pixel_error times heat_scale(full_scale), in float32 as metrics_error.comp computes it; pixels with
// NaN or Inf magenta, pixels covered in only one image blue, pixels covered in neither dark grey.
ImageF heat_map(const ImageF& image, const Coverage& image_cov, const ImageF& reference, const Coverage& reference_cov,
                double full_scale = 0.1);
inline float heat_scale(double full_scale) { return float(1.0 / full_scale); }

// Coefficient of variation (standard deviation / mean) of a series; 0 for an empty or all-zero series.
double coefficient_of_variation(const std::vector<double>& values);

} // namespace shadelab
