// Graphics pipelines, one per (variant, light count, terms, ID output), specialised to the scene.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "scene/scene.h"
#include "shared.h"

namespace shadelab {

// Set 0: the frame's uniform buffer (binding 0), the objects' storage buffer (binding 1) and the
// lighting probe's (binding 2, written only where a probe is pinned, read only by PROBE shaders); and the
// push constants of each draw, its material and object index (DrawData in scene.glsl and scene_gpu.h).
inline constexpr uint32_t kDrawDataSize = 52;
struct PipelineLayout {
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
};

PipelineLayout create_pipeline_layout(const Context& ctx);
void destroy_pipeline_layout(const Context& ctx, PipelineLayout& layout);

// What of the scene a pipeline compiles in as specialisation constants (scene.glsl). The baked inputs:
// `parts` says which (SHADELAB_BAKED_* bits; 0 reads them all from the buffers), and
// values[id - SHADELAB_SPEC_EYE] is the float of constant ID id (shared.h gives the layout); bake_scene
// in gpu/scene_gpu.h fills them. And, baked or not, shininess_bits (gpu/scene_gpu.h): which of
// specular_power's two ways the pipeline has, and how long its loop is.
struct SceneConstants {
    int32_t parts = 0;
    std::array<float, SHADELAB_SPEC_END - SHADELAB_SPEC_EYE> values{};
    int32_t shininess_bits = 0;
    bool operator==(const SceneConstants&) const = default;
};

struct PipelineKey {
    Shading shading = Shading::Phong;
    int light_count = 1;                   // 0..SHADELAB_MAX_LIGHTS
    uint32_t terms = SHADELAB_TERM_ALL;    // SHADELAB_TERM_* bits
    bool write_ids = false;                // a second colour attachment, R32G32_UINT (object + 1, primitive)
    bool probe = false;                    // the PROBE shaders: the probe pixel's record (shaders/probe.glsl)
    VkFormat color_format = VK_FORMAT_R32G32B32A32_SFLOAT;  // kColorFormat or kColorFormat8
    SceneConstants scene;                  // nothing baked by default
};

inline constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;  // linear float: NaN stays visible
// 8 bits per channel, linear: what a display frame needs, a quarter of the float target's bytes per
// pixel for lavapipe to clear, write and store. glmark2's off-screen target is RGBA8 too.
inline constexpr VkFormat kColorFormat8 = VK_FORMAT_R8G8B8A8_UNORM;
inline constexpr VkFormat kIdFormat = VK_FORMAT_R32G32_UINT;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// The file name stem of a variant's shaders in shaders/: "flat", "gouraud", or "phong" (which
// Blinn-Phong shares through a specialisation constant).
const char* variant_shader_base(Shading shading);

// SPIR-V compiled at run time (gpu/glsl_compiler.h) to use instead of the embedded modules of the
// key's variant; an empty span keeps the embedded one. It must use the variant's vertex layout, and for
// a probe pipeline be compiled with PROBE.
struct ShaderCode {
    std::span<const uint32_t> vert;
    std::span<const uint32_t> frag;
};

// Back faces are culled; viewport, scissor and front face are dynamic (the front face flips for
// mirrored objects). `cache` may be VK_NULL_HANDLE (the bench probes a VkPipelineCache with it).
// Throws EnvironmentError on failure.
VkPipeline create_pipeline(const Context& ctx, const PipelineLayout& layout, const PipelineKey& key,
                           const ShaderCode& code = {}, VkPipelineCache cache = VK_NULL_HANDLE);

// A vertex and a fragment stage: the embedded SPIR-V files `vert` and `frag` (names as in shaders.h),
// or `code`'s modules where given, both specialised by `spec`. build_pipeline destroys the modules.
using ShaderStages = std::array<VkPipelineShaderStageCreateInfo, 2>;
ShaderStages create_stages(const Context& ctx, const std::string& vert, const std::string& frag, const ShaderCode& code = {},
                           const VkSpecializationInfo* spec = nullptr);

// What the pipelines here differ in. All of them draw triangle lists with back faces culled, one
// viewport, viewport, scissor and front face dynamic, a depth test against kDepthFormat, and no blending.
struct PipelineState {
    ShaderStages stages{};
    const VkPipelineVertexInputStateCreateInfo* vertex_input = nullptr;
    std::span<const VkFormat> color_formats;  // one or two attachments
    VkPolygonMode polygon_mode = VK_POLYGON_MODE_FILL;
    float depth_bias_constant = 0.0f;  // the bias is off while both factors are 0
    float depth_bias_slope = 0.0f;
    bool depth_write = true;
    VkCompareOp depth_compare = VK_COMPARE_OP_LESS;
};

// Throws EnvironmentError on failure. The stages' modules are destroyed either way.
VkPipeline build_pipeline(const Context& ctx, const PipelineLayout& layout, const PipelineState& state,
                          VkPipelineCache cache = VK_NULL_HANDLE);

} // namespace shadelab
