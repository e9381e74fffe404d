#include "normal_map.hpp"

#include "descriptors.hpp"
#include "maps.h"
#include "paths.hpp"
#include "pipeline.hpp"
#include "texture.hpp"

namespace lit {

Image make_normal_map(const Context& ctx, const ImageData& heights, float strength) {
    // What the dispatch reads, kept until it has run (submit does not wait for it).
    struct Inputs {
        Image height;
        UniqueSampler sampler;
        DescriptorSets sets;
        Pipeline compute;
    };
    // Everything that can fail is made before the height map's upload: from then on the upload
    // may be running, and its image must outlive it.
    Image normal =
        make_image(ctx, {.extent = {heights.width, heights.height},
                         .format = kNormalMapFormat,
                         .usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                  VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    UniqueSampler sampler = make_sampler(ctx, {.use_mipmaps = false});
    DescriptorSets sets(
        ctx, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
              {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
    sets.write_image(1, normal.view, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
    Pipeline compute = make_compute_pipeline(ctx, {.shader = "15_bump_to_normal.comp",
                                                   .sets = {sets.layout()},
                                                   .push_constant_size = sizeof(float)});
    // The shader reads exact texels with texelFetch, so neither mip levels nor filtering matter.
    Image height = make_texture(ctx, heights, {.mipmaps = false});
    sets.write_image(0, height.view, sampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    const auto in = std::make_shared<const Inputs>(
        Inputs{std::move(height), std::move(sampler), std::move(sets), std::move(compute)});
    const uint32_t group = LIT_NORMAL_MAP_GROUP;
    ctx.submit(
        [&](VkCommandBuffer cmd) {
            barrier(cmd, {.image = normal,
                          .dst_stage = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          .dst_access = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                          .new_layout = VK_IMAGE_LAYOUT_GENERAL});
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, in->compute.pipeline);
            VkDescriptorSet set = in->sets.set(0);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, in->compute.layout, 0, 1,
                                    &set, 0, nullptr);
            vkCmdPushConstants(cmd, in->compute.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0,
                               sizeof(float), &strength);
            vkCmdDispatch(cmd, (heights.width + group - 1) / group,
                          (heights.height + group - 1) / group, 1);
            // Every later frame's fragment shader samples what the dispatch wrote.
            barrier(cmd, {.image = normal,
                          .src_stage = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          .src_access = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                          .dst_stage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                          .dst_access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                          .old_layout = VK_IMAGE_LAYOUT_GENERAL,
                          .new_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
        },
        in);
    return normal;
}

void NormalMapOptions::declare(Params& params) {
    params.option("--height-map", "PATH", height_path_,
                  "height map to compute the normal map from (any format OpenImageIO reads, by "
                  "its extension; red channel)");
    params.option("--output-normal-map", "PATH", output_path_,
                  "write the normal map there after the last frame");
}

ImageData NormalMapOptions::heights() const {
    if (!output_path_.empty())
        check_writable(output_path_);
    return read_image(height_path_.empty() ? asset_dir() / default_heights_
                                           : std::filesystem::path(height_path_));
}

Image NormalMapOptions::make(const Context& ctx, float strength) const {
    return make_normal_map(ctx, heights(), strength);
}

void NormalMapOptions::write(const Context& ctx, const Image& normals) const {
    if (output_path_.empty())
        return;
    const ImageData texels = download(ctx, normals, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    write_image(output_path_, texels.width, texels.height, texels.rgba);
    say_written(output_path_, texels.width, texels.height, "normal map");
}

} // namespace lit
