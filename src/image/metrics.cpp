#include "image/metrics.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "shared.h"

namespace shadelab {
namespace {

// A subnormal as 0, as shaders/metrics.glsl's flushed().
float flushed(float x) { return std::abs(x) < std::numeric_limits<float>::min() ? 0.0f : x; }

bool finite(const glm::vec4& p) { return std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b); }

// RMSE, PSNR and the shares from the sums and counts.
void finish(ErrorMetrics& m) {
    if (m.compared == 0) {
        m.psnr = 999;
        return;
    }
    const double n = double(m.compared);
    m.rmse = std::sqrt((m.sum_sq.x + m.sum_sq.y + m.sum_sq.z) / (3.0 * n));
    m.psnr = m.rmse > 0 ? 20.0 * std::log10(1.0 / m.rmse) : 999.0;
    m.over_2 = double(m.over_2_pixels) / n;
    m.over_8 = double(m.over_8_pixels) / n;
}

// Nearest rank: the 0-based index of the smallest error that at least 99% of `n` pixels do not exceed.
size_t p99_rank(int64_t n) { return size_t(std::ceil(0.99 * double(n))) - 1; }

} // namespace

PixelError pixel_error(const glm::vec4& a, const glm::vec4& b) {
    PixelError p;
    // One NaN would make every figure NaN, and a NaN RMSE passes a check written as `rmse > target`.
    // So a non-finite pixel is counted, and weighs as the largest error a colour can have.
    p.nonfinite = !finite(a) || !finite(b);
    if (p.nonfinite) {
        p.d = glm::vec3(1.0f);
    } else {
        for (int c = 0; c < 3; ++c)
            p.d[c] = std::min(flushed(std::abs(flushed(a[c]) - flushed(b[c]))), std::numeric_limits<float>::max());
    }
    p.e = std::max(std::max(p.d.r, p.d.g), p.d.b);
    return p;
}

int error_bin(float e) {
    if (e == 0) return 0;
    const uint32_t bits = std::bit_cast<uint32_t>(e);
    const int octave = int(bits >> 23) - 127 - SHADELAB_ERROR_BIN_LOWEST;
    if (octave < 0) return 1;
    if (octave >= SHADELAB_ERROR_BIN_OCTAVES) return SHADELAB_ERROR_BINS - 1;
    return 2 + octave * SHADELAB_ERROR_BIN_STEPS + int((bits >> (23 - SHADELAB_ERROR_BIN_STEP_BITS)) & (SHADELAB_ERROR_BIN_STEPS - 1));
}

BinRange error_bin_range(int bin) {
    const double lowest = std::ldexp(1.0, SHADELAB_ERROR_BIN_LOWEST);
    if (bin <= 0) return {0, 0};
    if (bin == 1) return {0, lowest};
    if (bin >= SHADELAB_ERROR_BINS - 1) return {std::ldexp(1.0, SHADELAB_ERROR_BIN_LOWEST + SHADELAB_ERROR_BIN_OCTAVES), INFINITY};
    const int octave = (bin - 2) / SHADELAB_ERROR_BIN_STEPS, step = (bin - 2) % SHADELAB_ERROR_BIN_STEPS;
    const double width = std::ldexp(lowest, octave) / SHADELAB_ERROR_BIN_STEPS;
    const double low = std::ldexp(lowest, octave) + step * width;
    return {low, low + width};
}

ErrorMetrics compare_images(const ImageF& image, const Coverage& image_cov, const ImageF& reference, const Coverage& reference_cov) {
    ErrorMetrics m;
    std::vector<float> errors;
    errors.reserve(image.pixels.size());
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        const bool a = image_cov[i] != 0, b = reference_cov[i] != 0;
        if (a != b) ++m.coverage_mismatch;
        if (!a || !b) continue;
        const PixelError p = pixel_error(image.pixels[i], reference.pixels[i]);
        m.nonfinite += p.nonfinite;
        // A float's square is exact in a double: only the sum rounds, as on the GPU.
        m.sum_sq += glm::dvec3(p.d) * glm::dvec3(p.d);
        errors.push_back(p.e);
        m.max_err = std::max(m.max_err, double(p.e));
        if (p.e > kOver2) ++m.over_2_pixels;
        if (p.e > kOver8) ++m.over_8_pixels;
    }
    m.compared = int64_t(errors.size());
    finish(m);
    if (errors.empty()) return m;
    const size_t rank = p99_rank(m.compared);
    std::nth_element(errors.begin(), errors.begin() + ptrdiff_t(rank), errors.end());
    m.p99_err = errors[rank];
    return m;
}

std::vector<uint32_t> error_histogram(const ImageF& image, const Coverage& image_cov, const ImageF& reference, const Coverage& reference_cov) {
    std::vector<uint32_t> bins(SHADELAB_ERROR_BINS, 0);
    for (size_t i = 0; i < image.pixels.size(); ++i)
        if (image_cov[i] && reference_cov[i]) ++bins[size_t(error_bin(pixel_error(image.pixels[i], reference.pixels[i]).e))];
    return bins;
}

ErrorMetrics error_metrics(ErrorMetrics m, const std::vector<uint32_t>& histogram) {
    finish(m);
    m.p99_err = 0;
    if (m.compared == 0) return m;
    const size_t rank = p99_rank(m.compared);
    uint64_t below = 0;
    for (size_t bin = 0; bin < histogram.size(); ++bin) {
        below += histogram[bin];
        if (below <= rank) continue;
        const BinRange r = error_bin_range(int(bin));
        m.p99_err = std::isinf(r.high) ? m.max_err : 0.5 * (r.low + r.high);
        break;
    }
    return m;
}

float intensity(const glm::vec4& p) {
    return finite(p) ? std::max(flushed(std::max(std::max(p.r, p.g), p.b)), 0.0f) : 0.0f;
}

Highlight find_highlight(const ImageF& specular, const Coverage& coverage) {
    Highlight h;
    float peak = 0;
    for (size_t i = 0; i < specular.pixels.size(); ++i)
        if (coverage[i]) peak = std::max(peak, intensity(specular.pixels[i]));
    h.peak = peak;
    if (peak <= 0) return h;
    double weight = 0;
    glm::dvec2 sum(0);
    for (int y = 0; y < specular.height; ++y)
        for (int x = 0; x < specular.width; ++x) {
            const size_t i = size_t(y) * size_t(specular.width) + size_t(x);
            const float v = intensity(specular.pixels[i]);
            // v + v is exact: the cut is v >= peak / 2 without a rounding, as metrics_centroid.comp has it.
            if (!coverage[i] || !(v + v >= peak)) continue;
            weight += v;
            sum += double(v) * glm::dvec2(x + 0.5, y + 0.5);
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
    const float scale = heat_scale(full_scale);
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        const bool a = image_cov[i] != 0, b = reference_cov[i] != 0;
        if (a != b) out.pixels[i] = glm::vec4(0.2f, 0.4f, 1.0f, 1);
        if (!a || !b) continue;
        const PixelError p = pixel_error(image.pixels[i], reference.pixels[i]);
        if (p.nonfinite) {
            out.pixels[i] = glm::vec4(1, 0, 1, 1);  // magenta: NaN or Inf, off the scale
            continue;
        }
        // Three ramps in turn: black to red, red to yellow, yellow to white.
        const float t = std::min(p.e * scale, 1.0f) * 3.0f;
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
