// Pipelines built once for each key and kept for a run. compare draws every scene and variant at each
// of its levels, and in both the colour and the specular-only picture; no level changes a pipeline, so
// a sweep that built one per picture spent about half its time in vkCreateGraphicsPipelines.
#pragma once
#include <map>
#include <span>
#include <vector>

#include "gpu/pipelines.h"

namespace shadelab {

struct PipelineStore {
    PipelineLayout layout;  // every pipeline's here; a renderer that takes one binds its sets with it
    std::map<std::vector<uint32_t>, VkPipeline> pipelines;  // by store_key
};

PipelineStore create_pipeline_store(const Context& ctx);
// Destroys every pipeline and the layout: after the last renderer that took one from the store.
void destroy_pipeline_store(const Context& ctx, PipelineStore& store);

// What a pipeline is built from, as words: the key's fields, the specialisation constants' bit
// patterns (so that a NaN or -0 matches only itself), and the run-time SPIR-V, if any.
std::vector<uint32_t> store_key(const PipelineKey& key, const ShaderCode& code);

// The store's pipeline for `key` and `code`, built by create_pipeline with the store's layout the first
// time it is asked for. It stays the store's: a caller never destroys it. Throws as create_pipeline does,
// and then keeps nothing.
VkPipeline store_pipeline(const Context& ctx, PipelineStore& store, const PipelineKey& key, const ShaderCode& code = {});

} // namespace shadelab
