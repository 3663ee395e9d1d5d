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
// A pixel's error is the largest absolute difference over R, G and B.
struct ErrorMetrics {
    int64_t compared = 0;           // pixels covered in both images
    int64_t coverage_mismatch = 0;  // pixels covered in exactly one: silhouette differences, not colour error
    int64_t nonfinite = 0;          // compared pixels with a NaN or Inf channel in either image; each counts as
                                    // error 1 (the whole range) in every channel, so the metrics stay finite
    double rmse = 0;                // sqrt of the mean squared channel difference over R, G, B of compared pixels
    double psnr = 0;                // 20 log10(1 / rmse), peak 1.0; +inf when rmse is 0 (stored as 999)
    double max_err = 0;             // the largest pixel error
    double p99_err = 0;             // the 99th percentile of pixel errors (nearest rank)
    double over_2 = 0;              // share of compared pixels with error > 2/255
    double over_8 = 0;              // share of compared pixels with error > 8/255
};

// `image` and `reference` must have the same size, and so must their coverage masks.
ErrorMetrics compare_images(const ImageF& image, const Coverage& image_cov, const ImageF& reference, const Coverage& reference_cov);

// The highlight of a specular-only image (terms = SHADELAB_TERM_SPECULAR): intensity is the largest of
// R, G, B; the peak is the largest intensity on covered pixels; the centroid is the intensity-weighted
// mean position (pixel centres, x right, y down) of the covered pixels with intensity >= half the peak.
struct Highlight {
    double peak = 0;
    glm::dvec2 centroid{0, 0};
    int64_t pixels = 0;  // pixels at or above half the peak; 0 when the image has no highlight
};
Highlight find_highlight(const ImageF& specular, const Coverage& coverage);

// |peak - reference peak|, and the distance between centroids in pixels (0 if either has no highlight).
double peak_error(const Highlight& h, const Highlight& reference);
double centroid_distance(const Highlight& h, const Highlight& reference);

// A picture of the error: black (0) through red and yellow to white (at `full_scale` and above);
// pixels covered in only one image are blue, pixels covered in neither are dark grey.
ImageF heat_map(const ImageF& image, const Coverage& image_cov, const ImageF& reference, const Coverage& reference_cov,
                double full_scale = 0.1);

// Coefficient of variation (standard deviation / mean) of a series; 0 for an empty or all-zero series.
double coefficient_of_variation(const std::vector<double>& values);

} // namespace shadelab
