#include "gpu/pipeline_store.h"

#include <bit>

namespace shadelab {

PipelineStore create_pipeline_store(const Context& ctx) {
    PipelineStore store;
    store.layout = create_pipeline_layout(ctx);
    return store;
}

void destroy_pipeline_store(const Context& ctx, PipelineStore& store) {
    for (const auto& [key, pipeline] : store.pipelines) vkDestroyPipeline(ctx.device, pipeline, nullptr);
    destroy_pipeline_layout(ctx, store.layout);
    store = PipelineStore{};
}

std::vector<uint32_t> store_key(const PipelineKey& key, const ShaderCode& code) {
    std::vector<uint32_t> words = {uint32_t(key.shading),       uint32_t(key.light_count),   key.terms,
                                   uint32_t(key.write_ids),     uint32_t(key.probe),         uint32_t(key.color_format),
                                   uint32_t(key.scene.parts),   uint32_t(key.scene.shininess_bits)};
    for (float v : key.scene.values) words.push_back(std::bit_cast<uint32_t>(v));
    // The two modules' lengths first, so that no split of the same words between them reads alike.
    words.push_back(uint32_t(code.vert.size()));
    words.push_back(uint32_t(code.frag.size()));
    words.insert(words.end(), code.vert.begin(), code.vert.end());
    words.insert(words.end(), code.frag.begin(), code.frag.end());
    return words;
}

VkPipeline store_pipeline(const Context& ctx, PipelineStore& store, const PipelineKey& key, const ShaderCode& code) {
    std::vector<uint32_t> words = store_key(key, code);
    auto it = store.pipelines.find(words);
    if (it != store.pipelines.end()) return it->second;
    const VkPipeline pipeline = create_pipeline(ctx, store.layout, key, code);
    try {
        store.pipelines.emplace(std::move(words), pipeline);
    } catch (...) {
        vkDestroyPipeline(ctx.device, pipeline, nullptr);
        throw;
    }
    return pipeline;
}

} // namespace shadelab
