// Buffers, images and the image barrier every pass needs.
#pragma once

#include "context.hpp"

#include <span>

namespace lit {

struct Buffer {
    UniqueBuffer buffer;
    UniqueMemory memory;
    VkDeviceSize size = 0;
    void* mapped = nullptr; // host-visible buffers stay mapped for their whole life

    // The buffer goes before the memory bound to it. Members die in reverse order, so without
    // this the memory would be freed first, which best-practices validation reports; a move
    // assignment already replaces them in declaration order, buffer first.
    Buffer() = default;
    Buffer(Buffer&&) = default;
    Buffer& operator=(Buffer&&) = default;
    ~Buffer() { buffer.reset(); }

    operator VkBuffer() const { return buffer; }
};

// A host-visible, coherent buffer: uniforms, staging and readback.
Buffer make_host_buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage);

// A device-local buffer filled once, directly where that memory is host-visible, else through a
// staging copy: vertices, indices.
Buffer make_device_buffer(const Context& ctx, std::span<const std::byte> data,
                          VkBufferUsageFlags usage);

struct ImageDesc {
    VkExtent2D extent{};
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    VkImageUsageFlags usage = 0;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    uint32_t mip_levels = 1;
};

struct Image {
    UniqueImage image;
    UniqueMemory memory;
    UniqueImageView view;
    ImageDesc desc;

    // The view, then the image, then its memory (see Buffer).
    Image() = default;
    Image(Image&&) = default;
    Image& operator=(Image&&) = default;
    ~Image() {
        view.reset();
        image.reset();
    }

    operator VkImage() const { return image; }
};

Image make_image(const Context& ctx, const ImageDesc& desc);

// One synchronization2 image barrier: layout transition plus the execution and memory dependency.
struct ImageBarrier {
    VkImage image;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    VkPipelineStageFlags2 src_stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 src_access = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dst_stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dst_access = VK_ACCESS_2_NONE;
    VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout new_layout = VK_IMAGE_LAYOUT_UNDEFINED;
    uint32_t base_mip = 0;
    uint32_t mip_count = VK_REMAINING_MIP_LEVELS;
};

void barrier(VkCommandBuffer cmd, const ImageBarrier& b);

} // namespace lit
