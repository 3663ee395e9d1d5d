#include "compare/timing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace shadelab {

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const double at = std::clamp(q, 0.0, 1.0) * double(v.size() - 1);
    const size_t below = size_t(std::floor(at));
    const size_t above = std::min(below + 1, v.size() - 1);
    return v[below] + (at - double(below)) * (v[above] - v[below]);
}

Ranks quantile_interval(size_t n, double q) {
    const double nq = double(n) * q;
    const double reach = 1.96 * std::sqrt(nq * (1 - q));  // 1.96 standard deviations of Binomial(n, q)
    const double low = std::floor(nq - reach), high = std::ceil(nq + 1 + reach);
    if (low < 1 || high > double(n)) return {};
    return {size_t(low), size_t(high)};
}

double quantile_spread(std::vector<double> v, double q) {
    const Ranks r = quantile_interval(v.size(), q);
    const double at = quantile(v, q);
    if (r.low == 0 || !(at > 0)) return std::numeric_limits<double>::infinity();
    std::sort(v.begin(), v.end());
    return (v[r.high - 1] - v[r.low - 1]) / (2 * at);
}

bool timing_done(const std::vector<double>& wall_ms, const TimingRule& rule) {
    const int frames = int(wall_ms.size());
    if (frames < rule.min_frames) return false;
    if (frames >= rule.max_frames) return true;
    if (std::accumulate(wall_ms.begin(), wall_ms.end(), 0.0) >= rule.max_ms) return true;
    return quantile_spread(wall_ms, kCostQuantile) <= rule.spread;
}

} // namespace shadelab
