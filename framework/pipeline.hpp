// Graphics pipelines for dynamic rendering, described by what a sample varies and nothing else.
#pragma once

#include "context.hpp"
#include "paths.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace lit {

UniqueShaderModule load_shader(const Context& ctx, const std::string& name);

// The formats of the target a pipeline draws into (offscreen image or swapchain).
struct TargetFormats {
    VkFormat color = VK_FORMAT_UNDEFINED;
    VkFormat depth = VK_FORMAT_UNDEFINED;
};

struct PipelineDesc {
    std::string vertex; // compiled shader names, e.g. "01_unlit.vert"
    std::string fragment;
    std::vector<VkDescriptorSetLayout> sample_sets; // bound from set 1 on (set 0: the Scene)
    VkCullModeFlags cull = VK_CULL_MODE_BACK_BIT;
    VkPolygonMode polygon = VK_POLYGON_MODE_FILL;
    bool depth_test = true;
    bool vertex_input = true; // false: the vertex shader makes its own (fullscreen triangle)
    // Specialization constants: constant_id i of both stages gets constants[i]. One shader then
    // makes several pipelines (e.g. one per panel), each compiled with its own value.
    std::vector<int32_t> constants;
    // A depth-only pass (a shadow map, say): no colour attachment, and `fragment` may be empty
    // (no fragment stage). depth_format, when set, replaces the target's depth format.
    bool color_attachment = true;
    VkFormat depth_format = VK_FORMAT_UNDEFINED;
    // Depth bias on, its factors set while recording (vkCmdSetDepthBias), so they can change
    // every frame.
    bool depth_bias = false;
};

struct Pipeline {
    UniquePipelineLayout layout;
    UniquePipeline pipeline;
};

Pipeline make_pipeline(const Context& ctx, const TargetFormats& formats,
                       VkDescriptorSetLayout scene_set, const PipelineDesc& desc);

struct ComputeDesc {
    std::string shader;                      // e.g. "15_bump_to_normal.comp"
    std::vector<VkDescriptorSetLayout> sets; // from set 0 on: compute has no Scene block
    uint32_t push_constant_size = 0;         // bytes, pushed to the compute stage
};

Pipeline make_compute_pipeline(const Context& ctx, const ComputeDesc& desc);

} // namespace lit
