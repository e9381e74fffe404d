// 20 Shadow Mapping: a depth pass from the light, then a depth comparison per pixel
//
// Lecture slide: Summary: "we've neglected to mention shadow generation".
// What to look at: the cube and the sphere cast shadows on the floor, and the cube's faces turned
//   from the light lie in its own shadow. First the scene is drawn from the light into a depth
//   image, the shadow map (prepare()); then every pixel of the main pass is taken into the
//   light's view and compares its depth with the stored one: farther means something nearer
//   the light blocks it, and only the ambient term remains. Try depth_bias_slope=0: the lit
//   floor breaks into stripes of false shadow ("acne"), since the map holds one depth per texel
//   and a sloped surface is deeper than that a little way across each texel. The slope-scaled
//   bias pushes the stored depth back by as much as the surface slopes; far too much
//   (depth_bias_slope=150) and shadows shrink away from where objects meet the floor, the
//   cube's entirely ("peter-panning").
//   shadow_map_size=64 shows the map's texels as a staircase; pcf_radius softens it.
// See also: shaders/20_shadow_depth.vert, shaders/20_shadow_mapping.frag,
//   10_full_lighting (the same equation, no shadows), docs/20_shadow_mapping.md.
#include "app.hpp"
#include "scene.hpp"
#include "shadow.h"

class ShadowMapping : public lit::Sample {
public:
    ShadowMapping() {
        camera = shadows::camera();
        fold_panel = true; // unfolded, it covers the cube and most of its shadow
    }

    void declare(lit::Params& params) override {
        params.add("light_position", light_.position, -20.0f, 20.0f,
                   "where the point light is; the shadow map looks from there at the floor");
        params.add("shadow_map_size", map_size_, 16, shadows::kMaxMapSize,
                   "texels along each side of the shadow map: fewer, coarser shadow edges");
        params.add("depth_bias_constant", bias_constant_, 0.0f, 10000.0f,
                   "depth bias added to every stored depth, in units of the depth format's "
                   "resolution");
        params.add("depth_bias_slope", bias_slope_, 0.0f, 1000.0f,
                   "depth bias per unit of the surface's depth slope in the map; a plane is "
                   "acne-free from 2 x pcf_radius + 1, the cube's and sphere's edges need more");
        params.add("pcf_radius", pcf_radius_, 0, 4,
                   "percentage-closer filtering over (2r + 1)^2 texels; 0: one comparison");
        lit::add_switch(params, 'B', "depth_bias", bias_on_,
                        "the depth bias on, or off (acne everywhere)");
        params.key('P', "next PCF radius (0 to 4)",
                   [this] { pcf_radius_ = (pcf_radius_ + 1) % 5; });
        lit::bind_light_keys(params, light_.position);
    }

    void setup(lit::Renderer& renderer) override {
        const lit::Context& ctx = renderer.context();
        for (const shadows::Object& o : shadows::objects())
            objects_.push_back({renderer.mesh(o.mesh), o.model});

        // docs:begin shadow-map
        // A depth image the depth pass renders into and the main pass samples. It is made at
        // the largest size once; shadow_map_size picks how much of it the light's view uses.
        map_ = lit::make_image(
            ctx, {.extent = {shadows::kMaxMapSize, shadows::kMaxMapSize},
                  .format = shadows::kDepthFormat,
                  .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                  .aspect = VK_IMAGE_ASPECT_DEPTH_BIT});
        // A comparison sampler: it does not return the stored depth but 1 where the reference
        // depth the shader passes is <= the stored one (lit), else 0. Nearest texel, so PCF in
        // the shader sees each texel's own comparison.
        const VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                                       .magFilter = VK_FILTER_NEAREST,
                                       .minFilter = VK_FILTER_NEAREST,
                                       .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                       .addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                       .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                       .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                       .compareEnable = VK_TRUE,
                                       .compareOp = VK_COMPARE_OP_LESS_OR_EQUAL,
                                       .maxLod = 0.0f};
        VkSampler sampler;
        lit::check(vkCreateSampler(ctx.device(), &info, nullptr, &sampler), "vkCreateSampler");
        sampler_ = {ctx.device(), sampler};
        // docs:end shadow-map

        sets_ = renderer.descriptors(
            {{LIT_BINDING_SHADOW_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
              VK_SHADER_STAGE_FRAGMENT_BIT},
             {LIT_BINDING_SHADOW, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT,
              sizeof(lit::gpu::Shadow)}});
        sets_.write_image(LIT_BINDING_SHADOW_MAP, map_.view, sampler_,
                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        // Depth only: no colour attachment, no fragment shader; both faces, so closed objects
        // cast shadows whichever way their triangles turn to the light.
        depth_ = renderer.pipeline({.vertex = "20_shadow_depth.vert",
                                    .cull = VK_CULL_MODE_NONE,
                                    .color_attachment = false,
                                    .depth_format = shadows::kDepthFormat,
                                    .depth_bias = true});
        lit_ = renderer.pipeline({.vertex = "04_lighting_components.vert",
                                  .fragment = "20_shadow_mapping.frag",
                                  .sample_sets = {sets_.layout()}});
    }

    // docs:begin depth-pass
    void prepare(lit::Frame& frame) override {
        const uint32_t n = uint32_t(map_size_);
        const glm::mat4 light_view_proj = shadows::light_view_proj(light_.position);
        // The previous frame's main pass may still be sampling the map: its reads must finish
        // before the depth pass overwrites it (write-after-read). The old depths are cleared,
        // so they need not be kept (UNDEFINED).
        const VkPipelineStageFlags2 tests = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                            VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
        lit::barrier(frame.cmd, {.image = map_,
                                 .aspect = VK_IMAGE_ASPECT_DEPTH_BIT,
                                 .src_stage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                 .dst_stage = tests,
                                 .dst_access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                               VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                                 .old_layout = VK_IMAGE_LAYOUT_UNDEFINED,
                                 .new_layout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL});
        const VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                              .imageView = map_.view,
                                              .imageLayout =
                                                  VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                              .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                              .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                              .clearValue = {.depthStencil = {1.0f, 0}}};
        const VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                                        .renderArea = {{0, 0}, {n, n}},
                                        .layerCount = 1,
                                        .pDepthAttachment = &depth};
        vkCmdBeginRendering(frame.cmd, &rendering);
        // Not flipped: row 0 of the map is the light's NDC y = -1, so the main pass finds a
        // point's texel at ndc.xy * 0.5 + 0.5.
        const VkViewport viewport{0.0f, 0.0f, float(n), float(n), 0.0f, 1.0f};
        const VkRect2D scissor{{0, 0}, {n, n}};
        vkCmdSetViewport(frame.cmd, 0, 1, &viewport);
        vkCmdSetScissor(frame.cmd, 0, 1, &scissor);
        // Each stored depth is pushed back by constant x (the format's resolution) + slope x
        // (how fast the triangle's depth changes per texel): the slope-scaled bias.
        vkCmdSetDepthBias(frame.cmd, bias_on_ ? bias_constant_ : 0.0f, 0.0f,
                          bias_on_ ? bias_slope_ : 0.0f);
        vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depth_.pipeline);
        for (const Placed& o : objects_) {
            const lit::gpu::Draw draw{light_view_proj * o.model, o.model};
            vkCmdPushConstants(frame.cmd, depth_.layout,
                               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof draw, &draw);
            o.mesh.draw(frame.cmd);
        }
        vkCmdEndRendering(frame.cmd);
        // The depths must be written (the store happens in the late fragment tests) and
        // visible before the main pass's fragment shader samples them.
        lit::barrier(frame.cmd, {.image = map_,
                                 .aspect = VK_IMAGE_ASPECT_DEPTH_BIT,
                                 .src_stage = VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                                 .src_access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                                 .dst_stage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                 .dst_access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                 .old_layout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                 .new_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
        sets_.update(
            LIT_BINDING_SHADOW, frame.slot,
            lit::gpu::Shadow{light_view_proj,
                             {float(pcf_radius_), float(n), float(shadows::kMaxMapSize), 0.0f}});
    }
    // docs:end depth-pass

    void draw(lit::Frame& frame) override {
        lit::write_scene(frame.scene, light_, material_, terms_);
        frame.bind(lit_, sets_);
        for (const Placed& o : objects_) {
            frame.push(lit_, o.model, frame.aspect());
            o.mesh.draw(frame.cmd);
        }
    }

private:
    struct Placed {
        lit::Mesh mesh;
        glm::mat4 model;
    };
    lit::PointLight light_ = shadows::light();
    lit::Material material_ = shadows::material();
    lit::Terms terms_;
    int map_size_ = shadows::kMapSize, pcf_radius_ = shadows::kPcfRadius;
    float bias_constant_ = shadows::kBiasConstant, bias_slope_ = shadows::kBiasSlope;
    bool bias_on_ = true;
    std::vector<Placed> objects_;
    lit::Image map_;
    lit::UniqueSampler sampler_;
    lit::DescriptorSets sets_;
    lit::Pipeline depth_, lit_;
};

int main(int argc, char** argv) {
    return lit::run<ShadowMapping>(argc, argv);
}
