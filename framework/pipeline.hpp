// Graphics pipelines for dynamic rendering, described by what a sample varies and nothing else.
#pragma once

#include "context.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace lit {

// Where the build put the compiled shaders: <build dir>/shaders, found from the executable's
// own location so a sample runs from any working directory.
std::filesystem::path shader_dir();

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
};

struct Pipeline {
    UniquePipelineLayout layout;
    UniquePipeline pipeline;
};

Pipeline make_pipeline(const Context& ctx, const TargetFormats& formats,
                       VkDescriptorSetLayout scene_set, const PipelineDesc& desc);

} // namespace lit
