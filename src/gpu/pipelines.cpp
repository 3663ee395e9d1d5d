#include "gpu/pipelines.h"

#include <array>
#include <string>

#include "gpu/shaders.h"
#include "util/error.h"

namespace shadelab {
namespace {

VkShaderModule create_module(const Context& ctx, const std::string& name, std::span<const uint32_t> words) {
    if (words.empty()) words = builtin_spirv(name);
    if (words.empty()) throw EnvironmentError("internal: no embedded shader " + name);
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = words.size_bytes();
    info.pCode = words.data();
    VkShaderModule module;
    VK_CHECK(vkCreateShaderModule(ctx.device, &info, nullptr, &module));
    return module;
}

} // namespace

ShaderStages create_stages(const Context& ctx, const std::string& vert, const std::string& frag, const ShaderCode& code,
                           const VkSpecializationInfo* spec) {
    ShaderStages out{};
    VkShaderModule v = create_module(ctx, vert, code.vert);
    VkShaderModule f = VK_NULL_HANDLE;
    try {
        f = create_module(ctx, frag, code.frag);
    } catch (...) {
        vkDestroyShaderModule(ctx.device, v, nullptr);
        throw;
    }
    out[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, v, "main", spec};
    out[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, f, "main", spec};
    return out;
}

// The shader file pair of a variant: Blinn-Phong is Phong with a specialisation constant.
const char* variant_shader_base(Shading s) {
    switch (s) {
    case Shading::Flat: return "flat";
    case Shading::Gouraud: return "gouraud";
    case Shading::Phong:
    case Shading::BlinnPhong: return "phong";
    }
    return "phong";
}

PipelineLayout create_pipeline_layout(const Context& ctx) {
    PipelineLayout out;
    std::array<VkDescriptorSetLayoutBinding, 3> bindings{};
    bindings[0] = {SHADELAB_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                   VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    bindings[1] = {SHADELAB_BINDING_OBJECTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
                   VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    bindings[2] = {SHADELAB_BINDING_PROBE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
                   VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.bindingCount = uint32_t(bindings.size());
    set_info.pBindings = bindings.data();
    VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &set_info, nullptr, &out.set_layout));
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = 1;
    info.pSetLayouts = &out.set_layout;
    const VkPushConstantRange draw{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, kDrawDataSize};
    info.pushConstantRangeCount = 1;
    info.pPushConstantRanges = &draw;
    VK_CHECK(vkCreatePipelineLayout(ctx.device, &info, nullptr, &out.layout));
    return out;
}

void destroy_pipeline_layout(const Context& ctx, PipelineLayout& layout) {
    if (layout.layout) vkDestroyPipelineLayout(ctx.device, layout.layout, nullptr);
    if (layout.set_layout) vkDestroyDescriptorSetLayout(ctx.device, layout.set_layout, nullptr);
    layout = PipelineLayout{};
}

VkPipeline create_pipeline(const Context& ctx, const PipelineLayout& layout, const PipelineKey& key, const ShaderCode& code,
                           VkPipelineCache cache) {
    if (key.write_ids && !ctx.has_primitive_id)
        throw EnvironmentError("this Vulkan device has no geometryShader feature, needed for primitive IDs");
    if (key.probe && !ctx.has_probe)
        throw EnvironmentError("this Vulkan device lacks geometryShader, fragmentStoresAndAtomics or "
                               "vertexPipelineStoresAndAtomics, which the lighting probe needs");
    if (key.probe && key.write_ids) throw EnvironmentError("internal: a probe pipeline writes no ID attachment");
    struct Spec {
        int32_t light_count;
        int32_t terms;
        VkBool32 blinn;
        int32_t baked;
        std::array<float, SHADELAB_SPEC_END - SHADELAB_SPEC_EYE> values;
        int32_t shininess_bits;
        VkBool32 keep_nan;
    } spec{key.light_count, int32_t(key.terms), key.shading == Shading::BlinnPhong ? VK_TRUE : VK_FALSE,
           key.scene.parts, key.scene.values, key.scene.shininess_bits, key.color_format == kColorFormat ? VK_TRUE : VK_FALSE};
    std::array<VkSpecializationMapEntry, SHADELAB_SPEC_COUNT> entries{};
    entries[0] = {SHADELAB_SPEC_LIGHT_COUNT, offsetof(Spec, light_count), sizeof(int32_t)};
    entries[1] = {SHADELAB_SPEC_TERMS, offsetof(Spec, terms), sizeof(int32_t)};
    entries[2] = {SHADELAB_SPEC_BLINN, offsetof(Spec, blinn), sizeof(VkBool32)};
    entries[3] = {SHADELAB_SPEC_BAKED, offsetof(Spec, baked), sizeof(int32_t)};
    for (uint32_t id = SHADELAB_SPEC_EYE; id < SHADELAB_SPEC_END; ++id)
        entries[id] = {id, uint32_t(offsetof(Spec, values) + (id - SHADELAB_SPEC_EYE) * sizeof(float)), sizeof(float)};
    entries[SHADELAB_SPEC_SHININESS_BITS] = {SHADELAB_SPEC_SHININESS_BITS, offsetof(Spec, shininess_bits), sizeof(int32_t)};
    entries[SHADELAB_SPEC_KEEP_NAN] = {SHADELAB_SPEC_KEEP_NAN, offsetof(Spec, keep_nan), sizeof(VkBool32)};
    static_assert(SHADELAB_SPEC_BAKED == 3 && SHADELAB_SPEC_EYE == 4, "entries[id] is constant ID id");
    const VkSpecializationInfo spec_info{uint32_t(entries.size()), entries.data(), sizeof(spec), &spec};

    // Flat meshes carry the face normal and the triangle's centroid (flat_mesh in scene_gpu.h).
    const bool flat = key.shading == Shading::Flat;
    VkVertexInputBindingDescription binding{0, uint32_t((flat ? 9 : 6) * sizeof(float)), VK_VERTEX_INPUT_RATE_VERTEX};
    std::array<VkVertexInputAttributeDescription, 3> attributes{{
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 3 * sizeof(float)},
        {2, 0, VK_FORMAT_R32G32B32_SFLOAT, 6 * sizeof(float)},
    }};
    VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertex_input.vertexBindingDescriptionCount = 1;
    vertex_input.pVertexBindingDescriptions = &binding;
    vertex_input.vertexAttributeDescriptionCount = flat ? 3 : 2;
    vertex_input.pVertexAttributeDescriptions = attributes.data();

    const std::array<VkFormat, 2> color_formats{key.color_format, kIdFormat};
    const std::string base = variant_shader_base(key.shading);
    PipelineState state;
    // Phong's vertex shader is the same with a probe; flat's and Gouraud's pass it what they lit.
    const std::string vert = base + ".vert" + (key.probe && key.shading != Shading::Phong && key.shading != Shading::BlinnPhong ? ":PROBE" : "");
    const std::string frag = base + ".frag" + (key.write_ids ? ":WRITE_ID" : key.probe ? ":PROBE" : "");
    state.stages = create_stages(ctx, vert, frag, code, &spec_info);
    state.vertex_input = &vertex_input;
    state.color_formats = std::span(color_formats.data(), key.write_ids ? 2 : 1);
    return build_pipeline(ctx, layout, state, cache);
}

VkPipeline build_pipeline(const Context& ctx, const PipelineLayout& layout, const PipelineState& state, VkPipelineCache cache) {
    // The modules are not needed once the pipeline exists, nor after a failure.
    struct Release {
        const Context& ctx;
        const ShaderStages& stages;
        ~Release() {
            for (const VkPipelineShaderStageCreateInfo& s : stages) vkDestroyShaderModule(ctx.device, s.module, nullptr);
        }
    } release{ctx, state.stages};
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = state.polygon_mode;
    raster.cullMode = VK_CULL_MODE_BACK_BIT;
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.depthBiasEnable = state.depth_bias_constant != 0.0f || state.depth_bias_slope != 0.0f;
    raster.depthBiasConstantFactor = state.depth_bias_constant;
    raster.depthBiasSlopeFactor = state.depth_bias_slope;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = VK_TRUE;
    depth.depthWriteEnable = state.depth_write ? VK_TRUE : VK_FALSE;
    depth.depthCompareOp = state.depth_compare;
    std::array<VkPipelineColorBlendAttachmentState, 2> blend{};
    if (state.color_formats.size() > blend.size()) throw EnvironmentError("internal: at most 2 colour attachments");
    // Identical states (no independentBlend needed); the ID format's missing B and A are ignored.
    for (auto& b : blend) b.colorWriteMask = 0xF;
    VkPipelineColorBlendStateCreateInfo blend_state{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend_state.attachmentCount = uint32_t(state.color_formats.size());
    blend_state.pAttachments = blend.data();
    std::array<VkDynamicState, 3> dynamic{VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_FRONT_FACE};
    VkPipelineDynamicStateCreateInfo dynamic_state{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic_state.dynamicStateCount = uint32_t(dynamic.size());
    dynamic_state.pDynamicStates = dynamic.data();
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = uint32_t(state.color_formats.size());
    rendering.pColorAttachmentFormats = state.color_formats.data();
    rendering.depthAttachmentFormat = kDepthFormat;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = uint32_t(state.stages.size());
    info.pStages = state.stages.data();
    info.pVertexInputState = state.vertex_input;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend_state;
    info.pDynamicState = &dynamic_state;
    info.layout = layout.layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VK_CHECK(vkCreateGraphicsPipelines(ctx.device, cache, 1, &info, nullptr, &pipeline));
    return pipeline;
}

} // namespace shadelab
