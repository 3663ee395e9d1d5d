// A prepared scene on the GPU with its pipeline and target: render frames, time them, read them back.
#pragma once
#include <array>
#include <vector>

#include "gpu/frame.h"
#include "image/image.h"
#include "render/prepare.h"

namespace shadelab {

struct PipelineStore;

struct RenderOptions {
    uint32_t width = 512;
    uint32_t height = 512;
    Shading shading = Shading::Phong;
    uint32_t terms = SHADELAB_TERM_ALL;
    bool write_ids = false;  // also render the (object + 1, primitive) attachment, for the oracle
    // Draw with the PROBE shaders, which record what they evaluated at the probe pixel
    // (render/gpu_probe.h), a pixel set by set_probe_pixel. Not with write_ids. The picture is the same.
    bool probe = false;
    // Back faces dropped on the CPU before each frame (mesh/back_faces.h), not after lavapipe has
    // shaded their vertices; off leaves culling to the rasteriser alone. The picture is the same.
    bool cull_on_cpu = true;
    // The eye, the lights and a material every object shares compiled into the pipeline as
    // specialisation constants (scene.glsl says why): for pictures whose inputs stay put. update_uniforms
    // then builds a new pipeline when they change, so the viewer, whose inputs change every frame,
    // turns it off. The picture is the same.
    bool bake_scene = true;
    // kColorFormat (float; NaN and values above 1 stay visible to the metrics) or kColorFormat8 (what a
    // displayed frame needs: `bench` measures it by default). read_back gives floats either way.
    VkFormat color_format = kColorFormat;
    // The target mapped (RenderTarget), so that read_back reads the frame where it was drawn, without a
    // copy, a second submission or a readback buffer (the README's levers); on a GPU, or a device that
    // cannot, it copies as before. Off for what never reads the target back: `bench`, compare's timed
    // frames, and the viewer, which blits it to the window. The picture is the same.
    bool mapped_target = true;
    // The colour and ID images also storage images, for the metrics pass (gpu/metrics_pass.h) to read
    // where they lie: compare's and the viewer's heat map's frames. The picture is the same.
    bool metrics_input = false;
    std::vector<uint32_t> vert_spirv;  // run-time compiled replacements for the variant's shaders
    std::vector<uint32_t> frag_spirv;  // (gpu/glsl_compiler.h); empty keeps the embedded ones
    // Where set, the pipeline and its layout are taken from this store (gpu/pipeline_store.h), built
    // there the first time, and left there by destroy_renderer: for a run that draws the same variants
    // many times, as compare does. It must outlive the renderer. Null: the renderer builds and owns its own,
    // as `bench` needs for its set-up time. The picture is the same.
    PipelineStore* pipelines = nullptr;
};

struct Renderer {
    Context* ctx = nullptr;
    PreparedScene scene;
    RenderOptions options;
    PipelineLayout layout;                // options.pipelines' where set
    VkPipeline pipeline = VK_NULL_HANDLE;  // likewise
    SceneConstants constants;  // what `pipeline` was specialised to
    GpuScene gpu;
    RenderTarget target;
    FrameQueries queries;
    Buffer color_readback;
    Buffer id_readback;
    std::array<VkCommandBuffer, 2> cmds{};  // render_frames records one while the other renders
    VkFence fence = VK_NULL_HANDLE;
};

// Per-frame figures; the vectors hold one entry per timed frame.
struct FrameTimes {
    std::vector<double> wall_ms;  // CPU: from the submission to the fence (render_frames says what else)
    std::vector<double> gpu_ms;   // timestamp queries, top to bottom of the frame; empty without them
    uint64_t vertex_invocations = 0;  // the last frame's, from its statistics query; 0 without it
    uint64_t fragment_invocations = 0;
};

struct Readback {
    ImageF color;                   // linear float, straight from the float target, or bytes / 255
    std::vector<glm::uvec2> ids;    // per pixel (object + 1, the mesh's triangle); empty without write_ids
};

// An InputError naming --size unless a target of that size fits the device: each side within its image
// and framebuffer limits, and width * height * bytes_per_pixel within one allocation.
void check_target_size(const Context& ctx, uint32_t width, uint32_t height, VkDeviceSize bytes_per_pixel);

// Checks the size against the device's limits (InputError) and builds everything (EnvironmentError).
Renderer create_renderer(Context& ctx, PreparedScene scene, const RenderOptions& options);
void destroy_renderer(Renderer& renderer);

// A new target (and readback buffers) of width x height, for a window that changed size, and the
// uniforms for its aspect (update_uniforms). Only while no frame is in flight.
void resize_renderer(Renderer& renderer, uint32_t width, uint32_t height);

// Writes renderer.scene's camera, lights and materials to the GPU again, after they changed
// (aspect from the options' size), and builds a new pipeline if they were baked into the old one or a
// shininess changed how specular_power raises it (SceneConstants::shininess_bits).
// Meshes, the light count and the variant stay as they are. Only while no frame is in flight.
void update_uniforms(Renderer& renderer);

// Renders `frames` >= 1 frames, each submitted alone and waited for, and times each one. Each frame is
// culled on the CPU (as a camera that moves every frame would need) and recorded while the frame
// before it renders: lavapipe's vertex stage runs on one thread while its rasterisers wait, which
// leaves a core idle for it. So a frame's time runs from its submission to its fence and includes the
// next frame's cull and recording; the first frame's includes its own too. Without `with_queries` the
// frames carry no timestamps or statistics: on lavapipe each costs two scenes more (record_frame), so
// `bench` times the frames without them, as glmark2's run, and takes the GPU times from a second series.
FrameTimes render_frames(Renderer& renderer, int frames, bool with_queries = true);
// Renders one frame and times it as a frame in the middle of render_frames' series is timed: recorded
// beforehand, and timed from its submission to its fence with the next frame's cull and recording
// (done, then left unsubmitted) in that time.
FrameTimes render_steady_frame(Renderer& renderer, bool with_queries = true);
// Copies the last frame back to the host.
Readback read_back(Renderer& renderer);
// The last frame's colour where the host can read it without a copy of its own: in the target itself
// where it is mapped, else in the readback buffer it is copied into first. Valid until the next frame,
// resize or destroy_renderer. Only for the float target (`render` writes its PNG from it, so that a
// 512x512 frame costs 1 MiB of fresh memory, the PNG's bytes, not 4 more for a float copy).
FloatRows color_rows(Renderer& renderer);

// Takes the target out of the renderer, which then has none (until resize_renderer): the last frame
// stays on the device, for the metrics pass to read, after destroy_renderer, until destroy_target.
// Only while no frame is in flight.
RenderTarget take_target(Renderer& renderer);

// How many pixels of the last frame show an object: those whose depth is nearer than the clear value,
// 1, which is every pixel a fragment was drawn into (the renderer's pipelines test LESS and write depth).
// Copies the depth image out in a submission of its own, 4 bytes a pixel; only while no frame is in flight.
uint64_t covered_pixels(Renderer& renderer);

double median(std::vector<double> values);

} // namespace shadelab
