#include "image/metrics.h"

#include <algorithm>
#include <cmath>

namespace shadelab {
namespace {

double pixel_error(const glm::vec4& a, const glm::vec4& b) {
    const glm::dvec3 d = glm::abs(glm::dvec3(a) - glm::dvec3(b));
    return std::max({d.x, d.y, d.z});
}

double intensity(const glm::vec4& p) { return std::max({double(p.r), double(p.g), double(p.b)}); }

bool finite(const glm::vec4& p) { return std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b); }

} // namespace

ErrorMetrics compare_images(const ImageF& image, const Coverage& image_cov, const ImageF& reference, const Coverage& reference_cov) {
    ErrorMetrics m;
    std::vector<double> errors;
    errors.reserve(image.pixels.size());
    double sum_sq = 0;
    int64_t over_2 = 0, over_8 = 0;
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        const bool a = image_cov[i] != 0, b = reference_cov[i] != 0;
        if (a != b) ++m.coverage_mismatch;
        if (!a || !b) continue;
        // One NaN would make every figure NaN, and a NaN RMSE passes a check written as `rmse > target`.
        // So a non-finite pixel is counted, and weighs as the largest error a colour can have.
        const bool bad = !finite(image.pixels[i]) || !finite(reference.pixels[i]);
        m.nonfinite += bad;
        const glm::dvec3 d = bad ? glm::dvec3(1) : glm::dvec3(image.pixels[i]) - glm::dvec3(reference.pixels[i]);
        sum_sq += glm::dot(d, d);
        const double e = bad ? 1.0 : pixel_error(image.pixels[i], reference.pixels[i]);
        errors.push_back(e);
        // A small allowance, so that a difference of exactly k/255 in float is not counted as over k/255.
        if (e > 2.0 / 255.0 + 1e-7) ++over_2;
        if (e > 8.0 / 255.0 + 1e-7) ++over_8;
    }
    m.compared = int64_t(errors.size());
    if (errors.empty()) {
        m.psnr = 999;
        return m;
    }
    const double n = double(errors.size());
    m.rmse = std::sqrt(sum_sq / (3.0 * n));
    m.psnr = m.rmse > 0 ? 20.0 * std::log10(1.0 / m.rmse) : 999.0;
    m.max_err = *std::max_element(errors.begin(), errors.end());
    // Nearest rank: the smallest error that at least 99% of pixels do not exceed.
    const size_t rank = size_t(std::ceil(0.99 * n)) - 1;
    std::nth_element(errors.begin(), errors.begin() + ptrdiff_t(rank), errors.end());
    m.p99_err = errors[rank];
    m.over_2 = double(over_2) / n;
    m.over_8 = double(over_8) / n;
    return m;
}

Highlight find_highlight(const ImageF& specular, const Coverage& coverage) {
    Highlight h;
    for (size_t i = 0; i < specular.pixels.size(); ++i)
        if (coverage[i]) h.peak = std::max(h.peak, intensity(specular.pixels[i]));
    if (h.peak <= 0) return h;
    double weight = 0;
    glm::dvec2 sum(0);
    for (int y = 0; y < specular.height; ++y)
        for (int x = 0; x < specular.width; ++x) {
            const size_t i = size_t(y) * size_t(specular.width) + size_t(x);
            const double v = intensity(specular.pixels[i]);
            if (!coverage[i] || v < 0.5 * h.peak) continue;
            weight += v;
            sum += v * glm::dvec2(x + 0.5, y + 0.5);
            ++h.pixels;
        }
    h.centroid = sum / weight;
    return h;
}

double peak_error(const Highlight& h, const Highlight& reference) { return std::abs(h.peak - reference.peak); }

double centroid_distance(const Highlight& h, const Highlight& reference) {
    if (h.pixels == 0 || reference.pixels == 0) return 0;
    return glm::length(h.centroid - reference.centroid);
}

ImageF heat_map(const ImageF& image, const Coverage& image_cov, const ImageF& reference, const Coverage& reference_cov,
                double full_scale) {
    ImageF out(image.width, image.height, glm::vec4(0.15f, 0.15f, 0.15f, 1));
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        const bool a = image_cov[i] != 0, b = reference_cov[i] != 0;
        if (a != b) out.pixels[i] = glm::vec4(0.2f, 0.4f, 1.0f, 1);
        if (!a || !b) continue;
        if (!finite(image.pixels[i]) || !finite(reference.pixels[i])) {
            out.pixels[i] = glm::vec4(1, 0, 1, 1);  // magenta: NaN or Inf, off the scale
            continue;
        }
        // Three ramps in turn: black to red, red to yellow, yellow to white.
        const float t = float(std::clamp(pixel_error(image.pixels[i], reference.pixels[i]) / full_scale, 0.0, 1.0)) * 3.0f;
        out.pixels[i] = glm::vec4(std::min(t, 1.0f), std::clamp(t - 1.0f, 0.0f, 1.0f), std::clamp(t - 2.0f, 0.0f, 1.0f), 1);
    }
    return out;
}

double coefficient_of_variation(const std::vector<double>& values) {
    if (values.empty()) return 0;
    double mean = 0;
    for (double v : values) mean += v;
    mean /= double(values.size());
    if (mean == 0) return 0;
    double var = 0;
    for (double v : values) var += (v - mean) * (v - mean);
    return std::sqrt(var / double(values.size())) / std::abs(mean);
}

} // namespace shadelab
