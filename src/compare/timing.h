// How long `compare` times the configurations of a scene: the rule that stops timing, and the order
// statistics it reads from the frame times.
#pragma once
#include <cstddef>
#include <vector>

namespace shadelab {

// The quantile of a configuration's frame times that is its cost (recommend ranks by it): the 10th
// percentile. The frames near it are those the machine's other work left alone; on a loaded machine
// the median moves with that work, by more than configurations of a like cost differ.
constexpr double kCostQuantile = 0.1;

// Configurations timed together get a frame each a round (time_together), each until the first frame
// after which one of these holds for it, and never before min_frames: its cost is settled
// (quantile_spread of kCostQuantile at most `spread`), it has max_frames frames, or its frames have
// taken max_ms in all.
struct TimingRule {
    int min_frames = 5;
    int max_frames = 2000;
    double max_ms = 200;
    double spread = 0.01;
};

// The q-th quantile (0 <= q <= 1) of `values`, interpolated linearly between the order statistics
// (q = 0.5 is the median); 0 for no values.
double quantile(std::vector<double> values, double q);

// The 1-based ranks of the order statistics that bound the q-th quantile's distribution-free 95%
// confidence interval among n values: floor(nq - 1.96 s) and ceil(nq + 1 + 1.96 s), s = sqrt(nq(1 - q)),
// the normal approximation to Binomial(n, q) rounded outwards. Both 0 where that would reach past the
// values: for the median below 8 values, for the 10th percentile below 53.
struct Ranks {
    size_t low = 0, high = 0;
};
Ranks quantile_interval(size_t n, double q);

// Half the width of that interval, relative to the quantile; infinite where there is no interval or
// the quantile is not positive.
double quantile_spread(std::vector<double> values, double q);

// Whether `wall_ms`, the frame times of one configuration so far, are enough under `rule`.
bool timing_done(const std::vector<double>& wall_ms, const TimingRule& rule);

} // namespace shadelab
