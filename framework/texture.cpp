#include "texture.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/packing.hpp>

namespace lit {

UniqueSampler make_sampler(const Context& ctx, const SamplerDesc& desc) {
    VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                             .magFilter = desc.filter,
                             .minFilter = desc.filter,
                             .mipmapMode = desc.mipmap,
                             .addressModeU = desc.address,
                             .addressModeV = desc.address,
                             .addressModeW = desc.address,
                             .maxLod = desc.use_mipmaps ? VK_LOD_CLAMP_NONE : 0.0f};
    VkSampler sampler;
    check(vkCreateSampler(ctx.device(), &info, nullptr, &sampler), "vkCreateSampler");
    return {ctx.device(), sampler};
}

std::vector<ImageData> mip_chain(const ImageData& base) {
    std::vector<ImageData> levels{base};
    while (levels.back().width > 1 || levels.back().height > 1) {
        const ImageData& src = levels.back();
        ImageData dst{std::max(1u, src.width / 2), std::max(1u, src.height / 2), {}};
        dst.rgba.resize(size_t(dst.width) * dst.height * 4);
        for (uint32_t y = 0; y < dst.height; ++y)
            for (uint32_t x = 0; x < dst.width; ++x)
                for (uint32_t c = 0; c < 4; ++c) {
                    // A side of 1 does not halve: the block then reads the same texel twice.
                    const uint32_t x0 = std::min(2 * x, src.width - 1),
                                   x1 = std::min(x0 + 1, src.width - 1);
                    const uint32_t y0 = std::min(2 * y, src.height - 1),
                                   y1 = std::min(y0 + 1, src.height - 1);
                    auto at = [&](uint32_t xx, uint32_t yy) {
                        return uint32_t(src.rgba[(size_t(yy) * src.width + xx) * 4 + c]);
                    };
                    const uint32_t sum = at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1);
                    dst.rgba[(size_t(y) * dst.width + x) * 4 + c] = uint8_t((sum + 2) / 4);
                }
        levels.push_back(std::move(dst));
    }
    return levels;
}

Image make_texture(const Context& ctx, const ImageData& pixels, const TextureDesc& desc) {
    if (pixels.width == 0 || pixels.height == 0 ||
        pixels.rgba.size() != size_t(pixels.width) * pixels.height * 4)
        throw Error("texture data does not match its size");
    const std::vector<ImageData> levels =
        desc.mipmaps ? mip_chain(pixels) : std::vector<ImageData>{pixels};
    VkDeviceSize total = 0;
    for (const ImageData& level : levels)
        total += level.rgba.size();
    Buffer staging = make_host_buffer(ctx, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);

    Image image =
        make_image(ctx, {.extent = {pixels.width, pixels.height},
                         .format = desc.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM,
                         .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                         .mip_levels = uint32_t(levels.size())});

    std::vector<VkBufferImageCopy> regions;
    VkDeviceSize offset = 0;
    for (uint32_t i = 0; i < levels.size(); ++i) {
        std::memcpy(static_cast<uint8_t*>(staging.mapped) + offset, levels[i].rgba.data(),
                    levels[i].rgba.size());
        regions.push_back({.bufferOffset = offset,
                           .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, i, 0, 1},
                           .imageExtent = {levels[i].width, levels[i].height, 1}});
        offset += levels[i].rgba.size();
    }
    // Kept until the copy has run (submit does not wait for it).
    const auto source = std::make_shared<const Buffer>(std::move(staging));
    ctx.submit(
        [&](VkCommandBuffer cmd) {
            barrier(cmd, {.image = image,
                          .dst_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                          .dst_access = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          .new_layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL});
            vkCmdCopyBufferToImage(cmd, *source, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                   uint32_t(regions.size()), regions.data());
            // Every later reader (fragment or compute shader) sees the copied texels.
            barrier(cmd, {.image = image,
                          .src_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                          .src_access = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          .dst_stage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          .dst_access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                          .old_layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                          .new_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
        },
        source);
    return image;
}

ImageData download(const Context& ctx, const Image& image, VkImageLayout layout) {
    const VkExtent2D extent = image.desc.extent;
    ImageData out{extent.width, extent.height, {}};
    const bool half = image.desc.format == VK_FORMAT_R16G16B16A16_SFLOAT;
    const VkDeviceSize texels = VkDeviceSize(extent.width) * extent.height;
    Buffer buffer =
        make_host_buffer(ctx, texels * (half ? 8 : 4), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    ctx.submit_now([&](VkCommandBuffer cmd) {
        // Whatever wrote the image before (any stage), the copy comes after it.
        barrier(cmd, {.image = image,
                      .src_stage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                      .src_access = VK_ACCESS_2_MEMORY_WRITE_BIT,
                      .dst_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                      .dst_access = VK_ACCESS_2_TRANSFER_READ_BIT,
                      .old_layout = layout,
                      .new_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                      .mip_count = 1});
        VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                 .imageExtent = {extent.width, extent.height, 1}};
        vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1,
                               &region);
        barrier(cmd, {.image = image,
                      .src_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                      .dst_stage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                      .dst_access = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                      .old_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                      .new_layout = layout,
                      .mip_count = 1});
        VkMemoryBarrier2 to_host{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                                 .srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT,
                                 .srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                 .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                                 .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT};
        VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                             .memoryBarrierCount = 1,
                             .pMemoryBarriers = &to_host};
        vkCmdPipelineBarrier2(cmd, &dep);
    });
    if (!half) {
        const auto* bytes = static_cast<const uint8_t*>(buffer.mapped);
        out.rgba.assign(bytes, bytes + buffer.size);
        return out;
    }
    const auto* halves = static_cast<const uint16_t*>(buffer.mapped);
    out.rgba.resize(texels * 4);
    for (size_t i = 0; i < out.rgba.size(); ++i) {
        const float c = std::clamp(glm::unpackHalf1x16(halves[i]), 0.0f, 1.0f);
        out.rgba[i] = uint8_t(std::lround(c * 255.0f));
    }
    return out;
}

} // namespace lit
