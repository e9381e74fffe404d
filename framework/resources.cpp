#include "resources.hpp"

#include <cstring>
#include <string>

namespace lit {

namespace {

UniqueMemory allocate(const Context& ctx, const VkMemoryRequirements& req,
                      VkMemoryPropertyFlags props) {
    VkMemoryAllocateInfo info{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                              .allocationSize = req.size,
                              .memoryTypeIndex = ctx.memory_type(req.memoryTypeBits, props)};
    VkDeviceMemory memory;
    check(vkAllocateMemory(ctx.device(), &info, nullptr, &memory), "vkAllocateMemory");
    return {ctx.device(), memory};
}

constexpr VkMemoryPropertyFlags kHostVisible =
    VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

// With `mappable`, memory with `props` that is also host-visible and coherent is taken when
// there is such a type, and the buffer comes back mapped.
Buffer make_buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                   VkMemoryPropertyFlags props, bool mappable = false) {
    Buffer out;
    out.size = size;
    VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                            .size = size,
                            .usage = usage,
                            .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
    VkBuffer buffer;
    check(vkCreateBuffer(ctx.device(), &info, nullptr, &buffer), "vkCreateBuffer");
    out.buffer = {ctx.device(), buffer};
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.device(), buffer, &req);
    if (mappable && ctx.find_memory_type(req.memoryTypeBits, props | kHostVisible))
        props |= kHostVisible;
    out.memory = allocate(ctx, req, props);
    check(vkBindBufferMemory(ctx.device(), buffer, out.memory, 0), "vkBindBufferMemory");
    if (props & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
        check(vkMapMemory(ctx.device(), out.memory, 0, VK_WHOLE_SIZE, 0, &out.mapped),
              "vkMapMemory");
    return out;
}

} // namespace

Buffer make_host_buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage) {
    return make_buffer(ctx, size, usage, kHostVisible);
}

Buffer make_device_buffer(const Context& ctx, std::span<const std::byte> data,
                          VkBufferUsageFlags usage) {
    // Where device-local memory is also host-visible (lavapipe's memory is the CPU's, as an
    // integrated GPU's is), the data is written into the buffer itself: no staging buffer, no
    // copy and no wait. Host writes before a vkQueueSubmit are visible to what it submits.
    Buffer out = make_buffer(ctx, data.size(), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, true);
    if (out.mapped) {
        std::memcpy(out.mapped, data.data(), data.size());
        return out;
    }
    Buffer staging = make_host_buffer(ctx, data.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    std::memcpy(staging.mapped, data.data(), data.size());
    ctx.submit_now([&](VkCommandBuffer cmd) {
        VkBufferCopy region{.size = data.size()};
        vkCmdCopyBuffer(cmd, staging, out, 1, &region);
    });
    // submit_now waited on a fence, which makes the copy visible to every later submission.
    return out;
}

Image make_image(const Context& ctx, const ImageDesc& desc) {
    // Image files are read up to 16384 pixels a side (LIT_MAX_IMAGE_SIDE); a device may make
    // smaller images only (lavapipe: 16384).
    const uint32_t largest = ctx.properties().limits.maxImageDimension2D;
    if (desc.extent.width > largest || desc.extent.height > largest)
        throw Error("a " + std::to_string(desc.extent.width) + "x" +
                    std::to_string(desc.extent.height) + " image is larger than this device's " +
                    "largest, " + std::to_string(largest) + " pixels a side");
    Image out;
    out.desc = desc;
    VkImageCreateInfo info{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
                           .imageType = VK_IMAGE_TYPE_2D,
                           .format = desc.format,
                           .extent = {desc.extent.width, desc.extent.height, 1},
                           .mipLevels = desc.mip_levels,
                           .arrayLayers = 1,
                           .samples = VK_SAMPLE_COUNT_1_BIT,
                           .tiling = VK_IMAGE_TILING_OPTIMAL,
                           .usage = desc.usage,
                           .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
                           .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
    VkImage image;
    check(vkCreateImage(ctx.device(), &info, nullptr, &image), "vkCreateImage");
    out.image = {ctx.device(), image};
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(ctx.device(), image, &req);
    out.memory = allocate(ctx, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    check(vkBindImageMemory(ctx.device(), image, out.memory, 0), "vkBindImageMemory");
    VkImageViewCreateInfo view{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                               .image = image,
                               .viewType = VK_IMAGE_VIEW_TYPE_2D,
                               .format = desc.format,
                               .subresourceRange = {desc.aspect, 0, desc.mip_levels, 0, 1}};
    VkImageView handle;
    check(vkCreateImageView(ctx.device(), &view, nullptr, &handle), "vkCreateImageView");
    out.view = {ctx.device(), handle};
    return out;
}

void barrier(VkCommandBuffer cmd, const ImageBarrier& b) {
    VkImageMemoryBarrier2 image{.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                                .srcStageMask = b.src_stage,
                                .srcAccessMask = b.src_access,
                                .dstStageMask = b.dst_stage,
                                .dstAccessMask = b.dst_access,
                                .oldLayout = b.old_layout,
                                .newLayout = b.new_layout,
                                .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                .image = b.image,
                                .subresourceRange = {b.aspect, b.base_mip, b.mip_count, 0, 1}};
    VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                         .imageMemoryBarrierCount = 1,
                         .pImageMemoryBarriers = &image};
    vkCmdPipelineBarrier2(cmd, &dep);
}

} // namespace lit
