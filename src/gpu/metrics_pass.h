// The metrics pass: compare's error figures, the heat map of the difference and the highlight's peak
// and centroid, computed by compute shaders (shaders/metrics_*.comp) from frames where they lie on the
// device. Only the sums, the counts and the error histogram (under 9 KiB) come back to the host, and
// the heat map where it is asked for. image/metrics.h computes the same on the CPU: the oracle.
#pragma once
#include <cstdint>
#include <vector>

#include "gpu/frame.h"
#include "image/metrics.h"

namespace shadelab {

// Sums in shaders/metrics.glsl, as the host reads it.
struct MetricSums {
    glm::dvec4 squares{0};    // the squared error summed per channel (w is 0)
    glm::dvec4 highlight{0};  // the highlight's intensities summed, and their products with x and with y
    uint32_t compared = 0, mismatched = 0, nonfinite = 0, over_2 = 0;
    uint32_t over_8 = 0, highlight_pixels = 0, largest = 0, peak = 0;  // largest, peak: a float's bits
};
static_assert(sizeof(MetricSums) == 96, "std430's layout of Sums");

struct MetricsPass {
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkPipeline error = VK_NULL_HANDLE;  // metrics_error.comp, and so on
    VkPipeline peak = VK_NULL_HANDLE;
    VkPipeline centroid = VK_NULL_HANDLE;
    VkPipeline reduce = VK_NULL_HANDLE;
    VkPipeline view_heat = VK_NULL_HANDLE;  // view_heat_map.comp; each pipeline is made when a job first needs it
    Buffer partials;       // SHADELAB_METRICS_INVOCATIONS MetricSums, one an invocation
    Buffer result;         // MetricSums, then the histogram's SHADELAB_ERROR_BINS counts
    Image heat;            // RGBA8 at `extent`: the heat map of the last job with a reference, or record_heat_map's
    Buffer heat_readback;  // where a job with copy_heat copies it
    VkExtent2D extent{};
};

// Whether the device can run the pass: shaderFloat64, and storage images of the colour, ID and heat
// map formats (Context::has_metrics_features).
bool metrics_pass_supported(const Context& ctx);

// For frames of `extent`. Throws EnvironmentError (on a device without metrics_pass_supported too).
MetricsPass create_metrics_pass(const Context& ctx, VkExtent2D extent);
void destroy_metrics_pass(const Context& ctx, MetricsPass& pass);
// A new heat map for frames of `extent` (the viewer's window resized). Only while no job is in flight.
void resize_metrics_pass(const Context& ctx, MetricsPass& pass, VkExtent2D extent);

// What one job measures. Each target is a frame as record_frame leaves it (in a submission before, or
// earlier in the same command buffer), of the pass's extent, made with RenderOptions::metrics_input.
struct MetricsJob {
    const RenderTarget* image = nullptr;      // required, with IDs: the picture, and the coverage for all below
    const RenderTarget* reference = nullptr;  // with IDs: the error figures and the heat map against it; null: none
    const RenderTarget* specular = nullptr;   // a specular-only frame whose highlight is found on image's coverage; null: none
    double full_scale = 0.1;                  // the heat map's white (heat_map in image/metrics.h)
    bool copy_heat = false;                   // also copy the heat map to heat_readback for the host
};

// Records the job into `cmd`, with the barriers that order it after the frames' rendering and its
// results before the host's reads (after the submission's fence). The targets' images are left in the
// layouts they were found in, so that read_back still reads them. No earlier job of this pass may be
// in flight: its descriptor set is rewritten.
void record_metrics(const Context& ctx, VkCommandBuffer cmd, MetricsPass& pass, const MetricsJob& job);

// The viewer's heat map (difference_heatmap in view/heatmap.h): each pixel's error of `image`
// against `reference`, colour only, coloured by the viewer's scale with `range` at its top, into
// pass.heat, left in TRANSFER_SRC_OPTIMAL for a blit; and the largest error, for read_largest_error
// once the submission has finished. The frames as for record_metrics, without IDs.
void record_heat_map(const Context& ctx, VkCommandBuffer cmd, MetricsPass& pass, const RenderTarget& image, const RenderTarget& reference,
                     float range);
float read_largest_error(const MetricsPass& pass);

struct MetricsResults {
    ErrorMetrics error;   // as compare_images, its p99_err from the histogram (error_metrics); zero without a reference
    Highlight highlight;  // as find_highlight; none without a specular frame
};
// The last job's results, once its submission has finished.
MetricsResults read_metrics(const MetricsPass& pass);
// The last job's raw sums and histogram, for the tests that hold them to the CPU's.
MetricSums read_metric_sums(const MetricsPass& pass);
std::vector<uint32_t> read_error_histogram(const MetricsPass& pass);
// The heat map the last job with copy_heat copied: RGBA8, extent.width * extent.height pixels.
std::vector<uint8_t> read_heat_map(const MetricsPass& pass);

// record_metrics in a submission of its own, waited for, then read_metrics.
MetricsResults run_metrics(const Context& ctx, MetricsPass& pass, const MetricsJob& job);

} // namespace shadelab
