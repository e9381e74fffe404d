// 15 Bump Map -> Normal Map: a compute shader turns heights into normals
//
// Lecture slides: "Key: Normal" ("Bump Map -> Normal Map"), "Normal Map Example", "Normal Map".
// What to look at: left, a greyscale height (bump) map; right, the tangent-space normal map a
//   compute shader derives from it every frame: each texel's normal from the slope of the
//   heights around it, stored as map = n / 2 + 0.5. Flat areas are (0.5, 0.5, 1): the blue tint
//   of every normal map, since a surface normal's z is positive in tangent space. Drag
//   `strength` to steepen the slopes.
// See also: shaders/15_bump_to_normal.comp, 16_normal_mapping (which lights with such a map),
//   docs/15_bump_to_normal.md.
//
//   15_bump_to_normal --height-map my_height.png --output-normal-map my_normals.png
// converts a height map of your own.
#include "app.hpp"
#include "maps.h"
#include "normal_map.hpp"
#include "scene.hpp"
#include "texture.hpp"

class BumpToNormal : public lit::Sample {
public:
    BumpToNormal() {
        size = {1024, 512};
        // Two images side by side, drawn without a camera.
        moves_camera = false;
        fold_panel = true;
    }

    void declare(lit::Params& params) override {
        params.add("strength", strength_, 0.0f, 64.0f,
                   "how steep a height step of 1 per texel makes the surface");
        options_.declare(params);
    }

    void setup(lit::Renderer& renderer) override {
        const lit::Context& ctx = renderer.context();
        const lit::ImageData heights = options_.heights();
        // Exact texels for the compute shader: no mip levels, read with texelFetch.
        height_ = lit::make_texture(ctx, heights, {.mipmaps = false});
        // The format make_normal_map uses for 16-18: 16-bit floats store a flat 0.5 exactly.
        normal_ =
            lit::make_image(ctx, {.extent = {heights.width, heights.height},
                                  .format = lit::kNormalMapFormat,
                                  .usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                           VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
        sampler_ = lit::make_sampler(ctx, {.use_mipmaps = false});

        compute_sets_ = renderer.descriptors(
            {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
             {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
        compute_sets_.write_image(0, height_.view, sampler_,
                                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        compute_sets_.write_image(1, normal_.view, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
        compute_ = renderer.compute_pipeline({.shader = "15_bump_to_normal.comp",
                                              .sets = {compute_sets_.layout()},
                                              .push_constant_size = sizeof(float)});

        // Two panels, each a texture on a quad: the height map and the normal map.
        const lit::BindingDesc texture{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       VK_SHADER_STAGE_FRAGMENT_BIT};
        show_height_ = renderer.descriptors({texture});
        show_height_.write_image(0, height_.view, sampler_,
                                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        show_normal_ = renderer.descriptors({texture});
        show_normal_.write_image(0, normal_.view, sampler_,
                                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        quad_ = renderer.pipeline({.vertex = "15_show_texture.vert",
                                   .fragment = "15_show_texture.frag",
                                   .sample_sets = {show_height_.layout()},
                                   .cull = VK_CULL_MODE_NONE,
                                   .depth_test = false,
                                   .vertex_input = false});
    }

    // docs:begin dispatch
    void prepare(lit::Frame& frame) override {
        // The previous frame's fragment shader may still sample the normal map: wait for it
        // before overwriting (write-after-read). Every texel is rewritten, so the old contents
        // can be discarded (UNDEFINED).
        lit::barrier(frame.cmd, {.image = normal_,
                                 .src_stage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                 .dst_stage = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                 .dst_access = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                 .old_layout = VK_IMAGE_LAYOUT_UNDEFINED,
                                 .new_layout = VK_IMAGE_LAYOUT_GENERAL});
        vkCmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, compute_.pipeline);
        VkDescriptorSet set = compute_sets_.set(frame.slot);
        vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, compute_.layout, 0, 1,
                                &set, 0, nullptr);
        vkCmdPushConstants(frame.cmd, compute_.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0,
                           sizeof(float), &strength_);
        const VkExtent2D extent = normal_.desc.extent;
        const uint32_t group = LIT_NORMAL_MAP_GROUP;
        vkCmdDispatch(frame.cmd, (extent.width + group - 1) / group,
                      (extent.height + group - 1) / group, 1);
        // The compute shader's writes must be finished and visible before the fragment shader
        // samples them: the barrier that makes the compute result a texture.
        lit::barrier(frame.cmd, {.image = normal_,
                                 .src_stage = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                 .src_access = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                 .dst_stage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                 .dst_access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                 .old_layout = VK_IMAGE_LAYOUT_GENERAL,
                                 .new_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
    }
    // docs:end dispatch

    void draw(lit::Frame& frame) override {
        frame.bind(quad_);
        const lit::DescriptorSets* panels[2] = {&show_height_, &show_normal_};
        for (uint32_t i = 0; i < 2; ++i) {
            frame.viewport(fitted(frame.column(i, 2)));
            frame.bind_sample_set(quad_, *panels[i]);
            vkCmdDraw(frame.cmd, 6, 1, 0, 0);
        }
    }

    void finish(const lit::Context& ctx) override { options_.write(ctx, normal_); }

private:
    // The largest area of the maps' shape centred in `panel`: a map is shown unstretched.
    VkRect2D fitted(VkRect2D panel) const {
        const VkExtent2D map = normal_.desc.extent;
        const uint64_t w = panel.extent.width, h = panel.extent.height;
        VkExtent2D e{uint32_t(w), uint32_t(h)};
        if (w * map.height > h * map.width) // the panel is wider than the map
            e.width = uint32_t(h * map.width / map.height);
        else
            e.height = uint32_t(w * map.height / map.width);
        return {{panel.offset.x + int32_t((w - e.width) / 2),
                 panel.offset.y + int32_t((h - e.height) / 2)},
                e};
    }

    float strength_ = bump_to_normal::kDefaultStrength;
    lit::NormalMapOptions options_{bump_to_normal::kDefaultHeightMap};
    lit::Image height_, normal_;
    lit::UniqueSampler sampler_;
    lit::DescriptorSets compute_sets_, show_height_, show_normal_;
    lit::Pipeline compute_, quad_;
};

int main(int argc, char** argv) {
    return lit::run<BumpToNormal>(argc, argv);
}
