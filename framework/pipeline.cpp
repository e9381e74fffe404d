#include "pipeline.hpp"

#include "mesh.hpp"
#include "shared.h"

#include <algorithm>
#include <fstream>

namespace lit {

namespace {

// A shader file must be a whole SPIR-V module before the driver sees it: a damaged or truncated
// .spv would make pipeline creation fail without naming the file (and can crash the validation
// layer's parser). A module's instructions fill it exactly, and its last one ends a function
// (function bodies come last in a module).
std::vector<uint32_t> read_spirv(const std::string& name) {
    const auto path = shader_dir() / (name + ".spv");
    if (const std::optional<std::string> why = why_unreadable(path); why == "no such file") {
        // Beside the others the build compiled, a missing one is a name no shader file has, or
        // one added since the last build.
        std::error_code ec;
        const bool built = !std::filesystem::is_empty(shader_dir(), ec) && !ec;
        throw Error("shader " + path.string() + " not found (" +
                    (built ? "the build compiled no shaders/" + name +
                                 ": is the name right, and was the project built since?"
                           : std::string("was the project built?")) +
                    ")");
    } else if (why)
        throw Error("shader " + path.string() + " cannot be read (" + *why +
                    "): build the project again");
    std::ifstream file(path, std::ios::binary | std::ios::ate);
    if (!file)
        throw Error("shader " + path.string() + " not found (was the project built?)");
    auto damaged = [&](const std::string& why) {
        return Error("shader " + path.string() + " is not a whole SPIR-V module (" + why +
                     "): build the project again");
    };
    const auto size = static_cast<size_t>(file.tellg());
    if (size % 4 != 0)
        throw damaged("its size, " + std::to_string(size) + " bytes, is not a number of words");
    std::vector<uint32_t> code(size / 4);
    file.seekg(0);
    file.read(reinterpret_cast<char*>(code.data()), static_cast<std::streamsize>(size));
    constexpr uint32_t kMagic = 0x07230203, kHeaderWords = 5, kOpFunctionEnd = 56;
    if (code.size() < kHeaderWords || code[0] != kMagic)
        throw damaged("no SPIR-V header");
    uint32_t last_op = 0;
    for (size_t i = kHeaderWords; i < code.size();) {
        const uint32_t words = code[i] >> 16;
        if (words == 0 || words > code.size() - i)
            throw damaged("the instruction at word " + std::to_string(i) + " is cut short");
        last_op = code[i] & 0xffff;
        i += words;
    }
    if (last_op != kOpFunctionEnd)
        throw damaged("it ends before its last function does");
    return code;
}

// The input locations a vertex shader declares, read from its SPIR-V, so a pipeline feeds it
// exactly the attributes it consumes (validation warns about the rest).
std::vector<uint32_t> input_locations(const std::vector<uint32_t>& code) {
    constexpr uint32_t kOpDecorate = 71, kOpVariable = 59, kLocation = 30, kInput = 1;
    std::vector<std::pair<uint32_t, uint32_t>> locations; // (id, location)
    std::vector<uint32_t> inputs;                         // ids of Input variables
    for (size_t i = 5; i < code.size();) {
        const uint32_t words = code[i] >> 16, op = code[i] & 0xffff; // whole: see read_spirv
        if (op == kOpDecorate && words >= 4 && code[i + 2] == kLocation)
            locations.emplace_back(code[i + 1], code[i + 3]);
        if (op == kOpVariable && words >= 4 && code[i + 3] == kInput)
            inputs.push_back(code[i + 2]);
        i += words;
    }
    std::vector<uint32_t> out;
    for (auto [id, location] : locations)
        if (std::find(inputs.begin(), inputs.end(), id) != inputs.end())
            out.push_back(location);
    return out;
}

UniqueShaderModule make_module(const Context& ctx, const std::vector<uint32_t>& code) {
    VkShaderModuleCreateInfo info{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                  .codeSize = code.size() * 4,
                                  .pCode = code.data()};
    VkShaderModule module;
    check(vkCreateShaderModule(ctx.device(), &info, nullptr, &module), "vkCreateShaderModule");
    return {ctx.device(), module};
}

} // namespace

UniqueShaderModule load_shader(const Context& ctx, const std::string& name) {
    return make_module(ctx, read_spirv(name));
}

Pipeline make_pipeline(const Context& ctx, const TargetFormats& formats,
                       VkDescriptorSetLayout scene_set, const PipelineDesc& desc) {
    Pipeline out;
    std::vector<VkDescriptorSetLayout> sets{scene_set};
    sets.insert(sets.end(), desc.sample_sets.begin(), desc.sample_sets.end());
    VkPushConstantRange push{.stageFlags =
                                 VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                             .offset = 0,
                             .size = sizeof(gpu::Draw)};
    VkPipelineLayoutCreateInfo layout_info{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                           .setLayoutCount = static_cast<uint32_t>(sets.size()),
                                           .pSetLayouts = sets.data(),
                                           .pushConstantRangeCount = 1,
                                           .pPushConstantRanges = &push};
    VkPipelineLayout layout;
    check(vkCreatePipelineLayout(ctx.device(), &layout_info, nullptr, &layout),
          "vkCreatePipelineLayout");
    out.layout = {ctx.device(), layout};

    const std::vector<uint32_t> vert_code = read_spirv(desc.vertex);
    UniqueShaderModule vert = make_module(ctx, vert_code);
    UniqueShaderModule frag;
    if (!desc.fragment.empty())
        frag = load_shader(ctx, desc.fragment);
    // Entries for ids a shader does not declare are ignored, so both stages share one map.
    std::vector<VkSpecializationMapEntry> entries;
    for (uint32_t i = 0; i < desc.constants.size(); ++i)
        entries.push_back({i, uint32_t(i * sizeof(int32_t)), sizeof(int32_t)});
    const VkSpecializationInfo specialization{.mapEntryCount = uint32_t(entries.size()),
                                              .pMapEntries = entries.data(),
                                              .dataSize = desc.constants.size() * sizeof(int32_t),
                                              .pData = desc.constants.data()};
    const VkSpecializationInfo* constants = entries.empty() ? nullptr : &specialization;
    VkPipelineShaderStageCreateInfo stages[] = {
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
         .stage = VK_SHADER_STAGE_VERTEX_BIT,
         .module = vert,
         .pName = "main",
         .pSpecializationInfo = constants},
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
         .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
         .module = frag,
         .pName = "main",
         .pSpecializationInfo = constants}};

    VkVertexInputBindingDescription binding{
        .binding = 0, .stride = sizeof(Vertex), .inputRate = VK_VERTEX_INPUT_RATE_VERTEX};
    const VkVertexInputAttributeDescription all_attributes[] = {
        {LIT_LOC_POSITION, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {LIT_LOC_NORMAL, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
        {LIT_LOC_UV, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)},
        {LIT_LOC_TANGENT, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, tangent)},
        {LIT_LOC_COLOR, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, color)}};
    std::vector<VkVertexInputAttributeDescription> attributes;
    for (uint32_t location : input_locations(vert_code))
        for (const auto& a : all_attributes)
            if (a.location == location)
                attributes.push_back(a);
    VkPipelineVertexInputStateCreateInfo vertex_input{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    if (desc.vertex_input) {
        vertex_input.vertexBindingDescriptionCount = 1;
        vertex_input.pVertexBindingDescriptions = &binding;
        vertex_input.vertexAttributeDescriptionCount = uint32_t(attributes.size());
        vertex_input.pVertexAttributeDescriptions = attributes.data();
    }
    VkPipelineInputAssemblyStateCreateInfo assembly{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
        .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST};
    VkPipelineViewportStateCreateInfo viewport{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
        .viewportCount = 1,
        .scissorCount = 1};
    // The framework flips the viewport (negative height), so counter-clockwise means front,
    // as in OpenGL and in every mesh of the suite.
    VkPipelineRasterizationStateCreateInfo raster{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
        .polygonMode = desc.polygon,
        .cullMode = desc.cull,
        .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
        .depthBiasEnable = desc.depth_bias,
        .lineWidth = 1.0f};
    VkPipelineMultisampleStateCreateInfo multisample{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
        .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT};
    VkPipelineDepthStencilStateCreateInfo depth{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
        .depthTestEnable = desc.depth_test,
        .depthWriteEnable = desc.depth_test,
        .depthCompareOp = VK_COMPARE_OP_LESS};
    VkPipelineColorBlendAttachmentState blend_attachment{
        .colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                          VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT};
    VkPipelineColorBlendStateCreateInfo blend{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
        .attachmentCount = desc.color_attachment ? 1u : 0u,
        .pAttachments = &blend_attachment};
    std::vector<VkDynamicState> dynamic_states{VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    if (desc.depth_bias)
        dynamic_states.push_back(VK_DYNAMIC_STATE_DEPTH_BIAS);
    VkPipelineDynamicStateCreateInfo dynamic{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
        .dynamicStateCount = uint32_t(dynamic_states.size()),
        .pDynamicStates = dynamic_states.data()};
    VkPipelineRenderingCreateInfo rendering{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
        .colorAttachmentCount = desc.color_attachment ? 1u : 0u,
        .pColorAttachmentFormats = desc.color_attachment ? &formats.color : nullptr,
        .depthAttachmentFormat =
            desc.depth_format != VK_FORMAT_UNDEFINED ? desc.depth_format : formats.depth};
    VkGraphicsPipelineCreateInfo info{.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                      .pNext = &rendering,
                                      .stageCount = desc.fragment.empty() ? 1u : 2u,
                                      .pStages = stages,
                                      .pVertexInputState = &vertex_input,
                                      .pInputAssemblyState = &assembly,
                                      .pViewportState = &viewport,
                                      .pRasterizationState = &raster,
                                      .pMultisampleState = &multisample,
                                      .pDepthStencilState = &depth,
                                      .pColorBlendState = &blend,
                                      .pDynamicState = &dynamic,
                                      .layout = layout};
    VkPipeline pipeline;
    check(vkCreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
          ("vkCreateGraphicsPipelines (" + desc.vertex +
           (desc.fragment.empty() ? "" : ", " + desc.fragment) + ")")
              .c_str());
    out.pipeline = {ctx.device(), pipeline};
    return out;
}

Pipeline make_compute_pipeline(const Context& ctx, const ComputeDesc& desc) {
    Pipeline out;
    VkPushConstantRange push{
        .stageFlags = VK_SHADER_STAGE_COMPUTE_BIT, .offset = 0, .size = desc.push_constant_size};
    VkPipelineLayoutCreateInfo layout_info{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
        .setLayoutCount = static_cast<uint32_t>(desc.sets.size()),
        .pSetLayouts = desc.sets.data(),
        .pushConstantRangeCount = desc.push_constant_size ? 1u : 0u,
        .pPushConstantRanges = &push};
    VkPipelineLayout layout;
    check(vkCreatePipelineLayout(ctx.device(), &layout_info, nullptr, &layout),
          "vkCreatePipelineLayout");
    out.layout = {ctx.device(), layout};
    UniqueShaderModule module = load_shader(ctx, desc.shader);
    VkComputePipelineCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
        .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                  .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                  .module = module,
                  .pName = "main"},
        .layout = layout};
    VkPipeline pipeline;
    check(vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
          ("vkCreateComputePipelines (" + desc.shader + ")").c_str());
    out.pipeline = {ctx.device(), pipeline};
    return out;
}

} // namespace lit
