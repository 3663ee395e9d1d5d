// Graphics pipelines, one per (variant, light count, terms, ID output), specialised to the scene.
#pragma once
#include <cstdint>
#include <span>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "scene/scene.h"
#include "shared.h"

namespace shadelab {

// Set 0: the frame's uniform buffer (binding 0) and the objects' storage buffer (binding 1); and the
// push constants of each draw, its material and object index (DrawData in scene.glsl and scene_gpu.h).
inline constexpr uint32_t kDrawDataSize = 52;
struct PipelineLayout {
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
};

PipelineLayout create_pipeline_layout(const Context& ctx);
void destroy_pipeline_layout(const Context& ctx, PipelineLayout& layout);

struct PipelineKey {
    Shading shading = Shading::Phong;
    int light_count = 1;                   // 0..SHADELAB_MAX_LIGHTS
    uint32_t terms = SHADELAB_TERM_ALL;    // SHADELAB_TERM_* bits
    bool write_ids = false;                // a second colour attachment, R32G32_UINT (object + 1, primitive)
    VkFormat color_format = VK_FORMAT_R32G32B32A32_SFLOAT;  // kColorFormat or kColorFormat8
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
// key's variant; an empty span keeps the embedded one. It must use the variant's vertex layout.
struct ShaderCode {
    std::span<const uint32_t> vert;
    std::span<const uint32_t> frag;
};

// Back faces are culled; viewport, scissor and front face are dynamic (the front face flips for
// mirrored objects). `cache` may be VK_NULL_HANDLE (the bench probes a VkPipelineCache with it).
// Throws EnvironmentError on failure.
VkPipeline create_pipeline(const Context& ctx, const PipelineLayout& layout, const PipelineKey& key,
                           const ShaderCode& code = {}, VkPipelineCache cache = VK_NULL_HANDLE);

} // namespace shadelab
