#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>

#include "gpu/pipeline_store.h"
#include "util/error.h"
#include "util/scope.h"

namespace shadelab {
namespace {

VkPipeline build_renderer_pipeline(const Renderer& r, const SceneConstants& constants) {
    const RenderOptions& o = r.options;
    PipelineKey key{o.shading, int(r.scene.scene.lights.size()), o.terms, o.write_ids, o.probe, o.color_format, constants};
    const ShaderCode code{o.vert_spirv, o.frag_spirv};
    return o.pipelines ? store_pipeline(*r.ctx, *o.pipelines, key, code) : create_pipeline(*r.ctx, r.layout, key, code);
}

// What a pipeline for the scene as it stands is specialised to: its eye, lights and material where
// they are baked, and in any case how specular_power raises its shininesses.
SceneConstants scene_constants(const Renderer& r) {
    SceneConstants b = r.options.bake_scene ? bake_scene(r.scene) : SceneConstants{};
    b.shininess_bits = shininess_bits(r.scene);
    return b;
}

// Whether the frames keep each mesh's numbers of the triangles drawn, which turn gl_PrimitiveID back
// into the mesh's triangle: for the ID attachment and the probe.
bool numbered(const Renderer& r) { return r.options.write_ids || r.options.probe; }

// Room for Gouraud's vertex colours, by gl_VertexIndex (the vertex's place in its block): every
// vertex of the scene where it lies in one block. With more, two blocks' vertices would share places.
uint32_t probe_vertices(const Renderer& r) {
    if (r.options.shading != Shading::Gouraud) return 0;
    if (r.gpu.blocks.size() > 1)
        throw InputError("the Gouraud probe needs the scene's meshes in one memory block, and this one has " +
                         std::to_string(r.gpu.blocks.size()));
    uint32_t n = 0;
    for (const GpuMesh& m : r.gpu.meshes)
        n = std::max(n, uint32_t(m.base_vertex) + uint32_t(m.vertex_bytes / (6 * sizeof(float))));
    return n;
}

// Bytes a pixel in the colour target: 16 in float.
VkDeviceSize color_texel(const RenderOptions& o) { return o.color_format == kColorFormat8 ? 4 : sizeof(glm::vec4); }

// The target at the options' size and, where it is not mapped, the buffers it is copied back into.
void create_target_and_readback(Renderer& r) {
    const RenderOptions& o = r.options;
    r.target = create_target(*r.ctx, {o.width, o.height}, o.write_ids, o.color_format, o.mapped_target, o.metrics_input);
    if (r.target.mapped()) return;
    const VkDeviceSize pixels = VkDeviceSize(o.width) * o.height;
    r.color_readback = create_buffer(*r.ctx, pixels * color_texel(o), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    if (o.write_ids) r.id_readback = create_buffer(*r.ctx, pixels * sizeof(glm::uvec2), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

void destroy_target_and_readback(Renderer& r) {
    destroy_buffer(*r.ctx, r.color_readback);
    destroy_buffer(*r.ctx, r.id_readback);
    destroy_target(*r.ctx, r.target);
}

} // namespace

void check_target_size(const Context& ctx, uint32_t width, uint32_t height, VkDeviceSize bytes_per_pixel) {
    const std::string size = "--size " + std::to_string(width) + "x" + std::to_string(height);
    const uint32_t limit = std::min(ctx.properties.limits.maxImageDimension2D,
                                    std::min(ctx.properties.limits.maxFramebufferWidth, ctx.properties.limits.maxFramebufferHeight));
    if (width == 0 || height == 0 || width > limit || height > limit)
        throw InputError(size + ": each side must be between 1 and " + std::to_string(limit) + " on this device");
    const VkDeviceSize largest = VkDeviceSize(width) * height * bytes_per_pixel;
    if (largest > ctx.max_allocation)
        throw InputError(size + ": its colour target needs " + bytes_text(largest, true) + " in one allocation, and this device allows at most " +
                         bytes_text(ctx.max_allocation, false));
}

Renderer create_renderer(Context& ctx, PreparedScene scene, const RenderOptions& options) {
    // The colour target and, where it is not mapped, its readback buffer are the target's largest
    // allocations (16 bytes a pixel in float); upload_scene checks the meshes' against the same limit.
    check_target_size(ctx, options.width, options.height,
                      std::max<VkDeviceSize>(color_texel(options), options.write_ids ? sizeof(glm::uvec2) : 0));
    if (scene.scene.lights.size() > SHADELAB_MAX_LIGHTS)
        throw InputError("at most " + std::to_string(SHADELAB_MAX_LIGHTS) + " lights are supported");

    if (options.color_format != kColorFormat && options.color_format != kColorFormat8)
        throw EnvironmentError("internal: unsupported colour target format");
    Renderer r;
    r.ctx = &ctx;
    r.scene = std::move(scene);
    r.options = options;
    try {
        r.layout = options.pipelines ? options.pipelines->layout : create_pipeline_layout(ctx);
        r.constants = scene_constants(r);
        r.pipeline = build_renderer_pipeline(r, r.constants);
        const double aspect = double(options.width) / double(options.height);
        r.gpu = upload_scene(ctx, r.layout, r.scene, options.shading, aspect);
        if (options.probe) attach_probe(ctx, r.gpu, probe_vertices(r));
        create_target_and_readback(r);
        r.queries = create_queries(ctx);

        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = ctx.command_pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = uint32_t(r.cmds.size());
        VK_CHECK(vkAllocateCommandBuffers(ctx.device, &alloc, r.cmds.data()));
        VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VK_CHECK(vkCreateFence(ctx.device, &fence, nullptr, &r.fence));
    } catch (...) {
        destroy_renderer(r);
        throw;
    }
    return r;
}

void destroy_renderer(Renderer& r) {
    if (!r.ctx) return;
    const Context& ctx = *r.ctx;
    vkDeviceWaitIdle(ctx.device);
    if (r.fence) vkDestroyFence(ctx.device, r.fence, nullptr);
    if (r.cmds[0]) vkFreeCommandBuffers(ctx.device, ctx.command_pool, uint32_t(r.cmds.size()), r.cmds.data());
    destroy_queries(ctx, r.queries);
    destroy_target_and_readback(r);
    destroy_gpu_scene(ctx, r.gpu);
    if (!r.options.pipelines) {
        if (r.pipeline) vkDestroyPipeline(ctx.device, r.pipeline, nullptr);
        destroy_pipeline_layout(ctx, r.layout);
    }
    r = Renderer{};
}

void resize_renderer(Renderer& r, uint32_t width, uint32_t height) {
    destroy_target_and_readback(r);
    r.options.width = width;
    r.options.height = height;
    create_target_and_readback(r);
    update_uniforms(r);
}

void update_uniforms(Renderer& r) {
    const FrameData frame = frame_data(r.scene.scene, double(r.options.width) / double(r.options.height));
    std::memcpy(r.gpu.frame.mapped, &frame, sizeof(frame));
    for (size_t i = 0; i < r.scene.objects.size(); ++i) {
        const ObjectData object = object_data(r.scene.objects[i]);
        std::memcpy(static_cast<ObjectData*>(r.gpu.objects.mapped) + i, &object, sizeof(object));
        r.gpu.meshes[i].draw = draw_data(r.scene.objects[i], uint32_t(i));
    }
    if (r.options.cull_on_cpu) cull_back_faces(r.gpu, r.scene, numbered(r));
    // A change the pipeline was specialised to (a baked light moved, a shininess edited in the viewer
    // stopped being whole or needs another bit) needs a new one.
    const SceneConstants constants = scene_constants(r);
    if (constants == r.constants) return;
    VkPipeline pipeline = build_renderer_pipeline(r, constants);  // the old one stays if this throws
    if (!r.options.pipelines) vkDestroyPipeline(r.ctx->device, r.pipeline, nullptr);
    r.pipeline = pipeline;
    r.constants = constants;
}

namespace {

// Culls into half `slot` of the index buffers and records the frame that draws it into cmds[slot].
void prepare_frame(Renderer& r, int slot, bool with_queries) {
    if (r.options.cull_on_cpu) cull_back_faces(r.gpu, r.scene, numbered(r), slot);
    VkCommandBuffer cmd = r.cmds[size_t(slot)];
    VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    record_frame(cmd, r.target, r.gpu, r.layout, r.pipeline, glm::vec3(r.scene.scene.background),
                 with_queries ? &r.queries : nullptr);
    VK_CHECK(vkEndCommandBuffer(cmd));
}

// Submits cmds[slot] and waits for it, preparing the next frame into the other slot meanwhile if
// `next`; appends the frame's times, from `start` to its fence.
void run_frame(Renderer& r, int slot, bool next, bool with_queries, std::chrono::steady_clock::time_point start, FrameTimes& times) {
    const Context& ctx = *r.ctx;
    VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd_info.commandBuffer = r.cmds[size_t(slot)];
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmd_info;
    VK_CHECK(vkQueueSubmit2(ctx.queue, 1, &submit, r.fence));
    // The next frame's half and command buffer are the ones this frame does not read. It shares
    // the query pool, which it resets when it runs, after this frame's results are read below.
    if (next) prepare_frame(r, slot ^ 1, with_queries);
    VK_CHECK(vkWaitForFences(ctx.device, 1, &r.fence, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(ctx.device, 1, &r.fence));
    auto end = std::chrono::steady_clock::now();
    times.wall_ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
    if (with_queries) {
        const FrameResults q = read_queries(ctx, r.queries);
        times.gpu_ms.push_back(q.gpu_ms);
        times.vertex_invocations = q.vertex_invocations;
        times.fragment_invocations = q.fragment_invocations;
    }
}

} // namespace

FrameTimes render_frames(Renderer& r, int frames, bool with_queries) {
    FrameTimes times;
    times.wall_ms.reserve(size_t(frames));  // no allocation inside the timed loop
    times.gpu_ms.reserve(size_t(frames));
    auto start = std::chrono::steady_clock::now();
    prepare_frame(r, 0, with_queries);
    for (int f = 0; f < frames; ++f) {
        run_frame(r, f & 1, f + 1 < frames, with_queries, start, times);
        start = std::chrono::steady_clock::now();
    }
    return times;
}

FrameTimes render_steady_frame(Renderer& r, bool with_queries) {
    FrameTimes times;
    prepare_frame(r, 0, with_queries);
    run_frame(r, 0, true, with_queries, std::chrono::steady_clock::now(), times);
    return times;
}

namespace {

// Where an image's rows are read: in the image itself where it is mapped, else in the buffer it was
// copied into, one after another.
struct Rows {
    const char* first;
    VkDeviceSize pitch;
    const char* row(uint32_t y) const { return first + y * pitch; }
};
Rows rows_of(const Image& image, const Buffer& copy, size_t row_bytes) {
    if (image.mapped) return {static_cast<const char*>(image.mapped), image.row_pitch};
    return {static_cast<const char*>(copy.mapped), row_bytes};
}

// `rows` rows of `row_bytes` from `from` to one after another in `to`.
void copy_rows(void* to, const Rows& from, size_t row_bytes, uint32_t rows) {
    if (from.pitch == row_bytes) {
        std::memcpy(to, from.first, row_bytes * rows);
        return;
    }
    for (uint32_t y = 0; y < rows; ++y) std::memcpy(static_cast<char*>(to) + y * row_bytes, from.row(y), row_bytes);
}

// A mapped target holds the last frame as drawn, visible since its fence; else it is copied out.
void make_readable(Renderer& r) {
    if (!r.target.mapped())
        immediate_submit(*r.ctx, [&](VkCommandBuffer cmd) {
            record_readback(cmd, r.target, r.color_readback, r.options.write_ids ? &r.id_readback : nullptr);
        });
}

} // namespace

FloatRows color_rows(Renderer& r) {
    if (r.options.color_format != kColorFormat) throw std::logic_error("color_rows: the target is not float");
    make_readable(r);
    const Rows color = rows_of(r.target.color, r.color_readback, size_t(r.options.width) * sizeof(glm::vec4));
    return {color.first, size_t(color.pitch), int(r.options.width), int(r.options.height)};
}

Readback read_back(Renderer& r) {
    make_readable(r);
    const uint32_t width = r.options.width, height = r.options.height;
    const size_t color_row = size_t(width) * color_texel(r.options);
    const Rows color = rows_of(r.target.color, r.color_readback, color_row);
    Readback out;
    out.color = ImageF(int(width), int(height));
    if (r.options.color_format == kColorFormat8) {
        for (uint32_t y = 0; y < height; ++y) {
            const auto* bytes = reinterpret_cast<const uint8_t*>(color.row(y));
            glm::vec4* row = out.color.pixels.data() + size_t(y) * width;
            for (uint32_t x = 0; x < width; ++x)
                row[x] = glm::vec4(bytes[4 * x], bytes[4 * x + 1], bytes[4 * x + 2], bytes[4 * x + 3]) / 255.0f;
        }
    } else {
        copy_rows(out.color.pixels.data(), color, color_row, height);
    }
    if (r.options.write_ids) {
        out.ids.resize(out.color.pixels.size());
        const size_t id_row = size_t(width) * sizeof(glm::uvec2);
        copy_rows(out.ids.data(), rows_of(r.target.ids, r.id_readback, id_row), id_row, height);
        // gl_PrimitiveID counts the triangles drawn, which culling on the CPU made fewer.
        for (glm::uvec2& id : out.ids) {
            if (id.x == 0 || id.x > r.gpu.meshes.size()) continue;
            const std::vector<uint32_t>& drawn = r.gpu.meshes[id.x - 1].drawn_triangles;
            if (id.y < drawn.size()) id.y = drawn[id.y];
        }
    }
    return out;
}

RenderTarget take_target(Renderer& r) {
    RenderTarget t = r.target;
    r.target = RenderTarget{};
    return t;
}

uint64_t covered_pixels(Renderer& r) {
    const size_t pixels = size_t(r.options.width) * r.options.height;
    Buffer depth = create_buffer(*r.ctx, pixels * sizeof(float), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    const AtScopeEnd free{[&] { destroy_buffer(*r.ctx, depth); }};
    immediate_submit(*r.ctx, [&](VkCommandBuffer cmd) { record_depth_readback(cmd, r.target, depth); });
    const float* d = static_cast<const float*>(depth.mapped);
    uint64_t covered = 0;
    for (size_t i = 0; i < pixels; ++i) covered += d[i] < 1.0f;
    return covered;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace shadelab
