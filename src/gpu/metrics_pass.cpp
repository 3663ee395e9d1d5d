#include "gpu/metrics_pass.h"

#include <array>
#include <bit>
#include <cstring>
#include <string>

#include "gpu/shaders.h"
#include "shared.h"
#include "util/error.h"

namespace shadelab {
namespace {

// The push constants of shaders/metrics.glsl.
struct Settings {
    uint32_t width, height;
    uint32_t step_x, step_y;
    float over_2, over_8;
    float heat_scale;
};

Settings settings_for(const MetricsPass& p, float heat_scale) {
    return {p.extent.width, p.extent.height, SHADELAB_METRICS_INVOCATIONS % p.extent.width, SHADELAB_METRICS_INVOCATIONS / p.extent.width,
            kOver2, kOver8, heat_scale};
}

constexpr VkFormat kHeatFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkDeviceSize kResultBytes = sizeof(MetricSums) + SHADELAB_ERROR_BINS * sizeof(uint32_t);

bool can_store(const Context& ctx, VkFormat format) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(ctx.physical, format, &props);
    return props.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT;
}

VkPipeline compute_pipeline(const Context& ctx, VkPipelineLayout layout, const char* name) {
    const std::span<const uint32_t> words = find_spirv(name);
    if (words.empty()) throw EnvironmentError(std::string("internal: no embedded shader ") + name);
    VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    module_info.codeSize = words.size_bytes();
    module_info.pCode = words.data();
    VkShaderModule module;
    VK_CHECK(vkCreateShaderModule(ctx.device, &module_info, nullptr, &module));
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module, "main", nullptr};
    info.layout = layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    const VkResult r = vkCreateComputePipelines(ctx.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    vkDestroyShaderModule(ctx.device, module, nullptr);
    VK_CHECK(r);
    return pipeline;
}

void create_layouts(const Context& ctx, MetricsPass& p) {
    std::array<VkDescriptorSetLayoutBinding, 8> bindings{};
    for (uint32_t b = 0; b < bindings.size(); ++b) {
        const bool buffer = b == SHADELAB_METRICS_PARTIALS || b == SHADELAB_METRICS_RESULT;
        bindings[b] = {b, buffer ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT,
                       nullptr};
    }
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.bindingCount = uint32_t(bindings.size());
    set_info.pBindings = bindings.data();
    VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &set_info, nullptr, &p.set_layout));
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(Settings)};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = 1;
    info.pSetLayouts = &p.set_layout;
    info.pushConstantRangeCount = 1;
    info.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(ctx.device, &info, nullptr, &p.layout));

    const std::array<VkDescriptorPoolSize, 2> sizes{{{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 6}, {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}}};
    create_single_set(ctx, sizes, p.set_layout, p.pool, p.set);
}

// `images` (binding, image) and the buffers into the set; a binding not given keeps what it held, which
// no pipeline the job dispatches reads.
void write_set(const Context& ctx, const MetricsPass& p, const std::vector<std::pair<uint32_t, const Image*>>& images) {
    std::vector<VkDescriptorImageInfo> infos(images.size());
    std::vector<VkWriteDescriptorSet> writes;
    for (size_t i = 0; i < images.size(); ++i) {
        infos[i] = {VK_NULL_HANDLE, images[i].second->view, VK_IMAGE_LAYOUT_GENERAL};
        writes.push_back({VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, p.set, images[i].first, 0, 1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                          &infos[i], nullptr, nullptr});
    }
    const VkDescriptorBufferInfo partials{p.partials.buffer, 0, VK_WHOLE_SIZE}, result{p.result.buffer, 0, VK_WHOLE_SIZE};
    writes.push_back({VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, p.set, SHADELAB_METRICS_PARTIALS, 0, 1,
                      VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, nullptr, &partials, nullptr});
    writes.push_back({VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, p.set, SHADELAB_METRICS_RESULT, 0, 1,
                      VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, nullptr, &result, nullptr});
    vkUpdateDescriptorSets(ctx.device, uint32_t(writes.size()), writes.data(), 0, nullptr);
}

// A frame's image the job reads, with the target it belongs to, for its layout.
struct Input {
    const Image* image;
    const RenderTarget* target;
};

void barriers(VkCommandBuffer cmd, const std::vector<VkImageMemoryBarrier2>& images, const VkMemoryBarrier2& memory) {
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &memory;
    dep.imageMemoryBarrierCount = uint32_t(images.size());
    dep.pImageMemoryBarriers = images.data();
    vkCmdPipelineBarrier2(cmd, &dep);
}

// The start of a job: its counters at 0 (the histogram, the peak and the largest error are atomics),
// and with `partials`, so are the partials of the dispatches it leaves out, which the reduction adds
// all the same; the frames' attachment writes, wherever they were recorded, before the shaders' reads, each image once
// (the layout transitions chain to whatever barrier record_frame ended with, hence all commands); the
// heat map's old contents dropped, as every pixel is written again.
void begin_job(VkCommandBuffer cmd, const MetricsPass& p, const std::vector<Input>& inputs, bool partials) {
    vkCmdFillBuffer(cmd, p.result.buffer, 0, VK_WHOLE_SIZE, 0);
    if (partials) vkCmdFillBuffer(cmd, p.partials.buffer, 0, VK_WHOLE_SIZE, 0);
    std::vector<VkImageMemoryBarrier2> images;
    for (const Input& in : inputs)
        images.push_back(image_barrier(in.image->image, VK_IMAGE_ASPECT_COLOR_BIT, frame_layout(*in.target), VK_IMAGE_LAYOUT_GENERAL,
                                       VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT));
    images.push_back(image_barrier(p.heat.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                                   VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                   VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT));
    barriers(cmd, images,
             {VK_STRUCTURE_TYPE_MEMORY_BARRIER_2, nullptr, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
              VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
}

// The end of a job: the results to the host, the frames back in their layouts, the heat map ready
// for a copy or a blit.
void end_job(VkCommandBuffer cmd, const MetricsPass& p, const std::vector<Input>& inputs) {
    std::vector<VkImageMemoryBarrier2> images;
    for (const Input& in : inputs)
        images.push_back(image_barrier(in.image->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL, frame_layout(*in.target),
                                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0, frame_next_stage(*in.target),
                                       frame_next_access(*in.target)));
    images.push_back(image_barrier(p.heat.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                   VK_PIPELINE_STAGE_2_TRANSFER_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT));
    barriers(cmd, images,
             {VK_STRUCTURE_TYPE_MEMORY_BARRIER_2, nullptr, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
              VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT});
}

// The pipeline in `slot`, made the first time a job needs it: compare's four, or the viewer's one.
VkPipeline pipeline(const Context& ctx, const MetricsPass& p, VkPipeline& slot, const char* name) {
    if (!slot) slot = compute_pipeline(ctx, p.layout, name);
    return slot;
}

void check_extent(const MetricsPass& p, const RenderTarget* t) {
    if (t && (t->extent.width != p.extent.width || t->extent.height != p.extent.height))
        throw EnvironmentError("internal: a frame of another size than the metrics pass's");
}

void create_heat(const Context& ctx, MetricsPass& p) {
    p.heat = create_image(ctx, p.extent, kHeatFormat, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
    p.heat_readback = create_buffer(ctx, VkDeviceSize(p.extent.width) * p.extent.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

} // namespace

bool metrics_pass_supported(const Context& ctx) {
    return ctx.has_metrics_features && can_store(ctx, kColorFormat) && can_store(ctx, kIdFormat) && can_store(ctx, kHeatFormat);
}

MetricsPass create_metrics_pass(const Context& ctx, VkExtent2D extent) {
    if (!metrics_pass_supported(ctx))
        throw EnvironmentError("this Vulkan device cannot run the metrics pass (it needs shaderFloat64 and storage images of "
                               "R32G32_UINT): use --metrics cpu");
    MetricsPass p;
    p.extent = extent;
    try {
        create_layouts(ctx, p);
        p.partials = create_buffer(ctx, SHADELAB_METRICS_INVOCATIONS * sizeof(MetricSums),
                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        p.result = create_buffer(ctx, kResultBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        create_heat(ctx, p);
    } catch (...) {
        destroy_metrics_pass(ctx, p);
        throw;
    }
    return p;
}

void destroy_metrics_pass(const Context& ctx, MetricsPass& p) {
    if (!ctx.device) return;
    for (VkPipeline pipeline : {p.error, p.peak, p.centroid, p.reduce, p.view_heat})
        if (pipeline) vkDestroyPipeline(ctx.device, pipeline, nullptr);
    if (p.pool) vkDestroyDescriptorPool(ctx.device, p.pool, nullptr);  // and its set
    if (p.layout) vkDestroyPipelineLayout(ctx.device, p.layout, nullptr);
    if (p.set_layout) vkDestroyDescriptorSetLayout(ctx.device, p.set_layout, nullptr);
    destroy_buffer(ctx, p.partials);
    destroy_buffer(ctx, p.result);
    destroy_buffer(ctx, p.heat_readback);
    destroy_image(ctx, p.heat);
    p = MetricsPass{};
}

void resize_metrics_pass(const Context& ctx, MetricsPass& p, VkExtent2D extent) {
    destroy_image(ctx, p.heat);
    destroy_buffer(ctx, p.heat_readback);
    p.extent = extent;
    create_heat(ctx, p);
}

void record_metrics(const Context& ctx, VkCommandBuffer cmd, MetricsPass& p, const MetricsJob& job) {
    if (!job.image || !job.image->ids.image || (job.reference && !job.reference->ids.image))
        throw EnvironmentError("internal: the metrics pass needs frames with IDs");
    for (const RenderTarget* t : {job.image, job.reference, job.specular}) check_extent(p, t);
    std::vector<std::pair<uint32_t, const Image*>> bound{{SHADELAB_METRICS_HEAT, &p.heat}};
    std::vector<Input> inputs;
    const auto read = [&](uint32_t binding, const Image& image, const RenderTarget* target) {
        bound.push_back({binding, &image});
        for (const Input& in : inputs)
            if (in.image->image == image.image) return;  // one barrier an image
        inputs.push_back({&image, target});
    };
    read(SHADELAB_METRICS_IMAGE, job.image->color, job.image);
    read(SHADELAB_METRICS_IMAGE_IDS, job.image->ids, job.image);
    if (job.reference) {
        read(SHADELAB_METRICS_REFERENCE, job.reference->color, job.reference);
        read(SHADELAB_METRICS_REFERENCE_IDS, job.reference->ids, job.reference);
    }
    if (job.specular) read(SHADELAB_METRICS_SPECULAR, job.specular->color, job.specular);
    write_set(ctx, p, bound);
    begin_job(cmd, p, inputs, true);

    const Settings settings = settings_for(p, heat_scale(job.full_scale));
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &p.set, 0, nullptr);
    vkCmdPushConstants(cmd, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(settings), &settings);
    const auto dispatch = [&](VkPipeline& slot, const char* name, uint32_t groups) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline(ctx, p, slot, name));
        vkCmdDispatch(cmd, groups, 1, 1);
    };
    constexpr VkAccessFlags2 kReadWrite = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    // The error and the peak write apart (partials' error fields and the histogram; total.peak).
    if (job.reference) dispatch(p.error, "metrics_error.comp", SHADELAB_METRICS_GROUPS);
    if (job.specular) {
        dispatch(p.peak, "metrics_peak.comp", SHADELAB_METRICS_GROUPS);
        memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, kReadWrite);
        dispatch(p.centroid, "metrics_centroid.comp", SHADELAB_METRICS_GROUPS);
    }
    memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                   kReadWrite);
    dispatch(p.reduce, "metrics_reduce.comp", 1);
    end_job(cmd, p, inputs);
    if (job.copy_heat) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {p.extent.width, p.extent.height, 1};
        vkCmdCopyImageToBuffer(cmd, p.heat.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, p.heat_readback.buffer, 1, &region);
        transfer_to_host_barrier(cmd);
    }
}

void record_heat_map(const Context& ctx, VkCommandBuffer cmd, MetricsPass& p, const RenderTarget& image, const RenderTarget& reference,
                     float range) {
    check_extent(p, &image);
    check_extent(p, &reference);
    write_set(ctx, p, {{SHADELAB_METRICS_IMAGE, &image.color}, {SHADELAB_METRICS_REFERENCE, &reference.color}, {SHADELAB_METRICS_HEAT, &p.heat}});
    const std::vector<Input> inputs{{&image.color, &image}, {&reference.color, &reference}};
    begin_job(cmd, p, inputs, false);  // the viewer's shader sums nothing
    const Settings settings = settings_for(p, heat_scale(range));
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &p.set, 0, nullptr);
    vkCmdPushConstants(cmd, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(settings), &settings);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline(ctx, p, p.view_heat, "view_heat_map.comp"));
    vkCmdDispatch(cmd, SHADELAB_METRICS_GROUPS, 1, 1);
    end_job(cmd, p, inputs);
}

float read_largest_error(const MetricsPass& p) { return std::bit_cast<float>(read_metric_sums(p).largest); }

MetricSums read_metric_sums(const MetricsPass& p) {
    MetricSums s;
    std::memcpy(&s, p.result.mapped, sizeof(s));
    return s;
}

std::vector<uint32_t> read_error_histogram(const MetricsPass& p) {
    std::vector<uint32_t> bins(SHADELAB_ERROR_BINS);
    std::memcpy(bins.data(), static_cast<const char*>(p.result.mapped) + sizeof(MetricSums), bins.size() * sizeof(uint32_t));
    return bins;
}

MetricsResults read_metrics(const MetricsPass& p) {
    const MetricSums s = read_metric_sums(p);
    MetricsResults out;
    ErrorMetrics& e = out.error;
    e.compared = s.compared;
    e.coverage_mismatch = s.mismatched;
    e.nonfinite = s.nonfinite;
    e.sum_sq = glm::dvec3(s.squares);
    e.over_2_pixels = s.over_2;
    e.over_8_pixels = s.over_8;
    e.max_err = std::bit_cast<float>(s.largest);
    e = error_metrics(e, read_error_histogram(p));
    Highlight& h = out.highlight;
    h.peak = std::bit_cast<float>(s.peak);
    h.pixels = s.highlight_pixels;
    if (h.pixels > 0) h.centroid = glm::dvec2(s.highlight.y, s.highlight.z) / s.highlight.x;
    return out;
}

std::vector<uint8_t> read_heat_map(const MetricsPass& p) {
    const auto* first = static_cast<const uint8_t*>(p.heat_readback.mapped);
    return std::vector<uint8_t>(first, first + p.heat_readback.size);
}

MetricsResults run_metrics(const Context& ctx, MetricsPass& p, const MetricsJob& job) {
    immediate_submit(ctx, [&](VkCommandBuffer cmd) { record_metrics(ctx, cmd, p, job); });
    return read_metrics(p);
}

} // namespace shadelab
