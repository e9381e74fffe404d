#include "descriptors.hpp"

namespace lit {

DescriptorSets::DescriptorSets(const Context& ctx, std::vector<BindingDesc> bindings)
    : device_(ctx.device()), bindings_(std::move(bindings)) {
    std::vector<VkDescriptorSetLayoutBinding> layout_bindings;
    std::vector<VkDescriptorPoolSize> sizes;
    for (const BindingDesc& b : bindings_) {
        layout_bindings.push_back({.binding = b.binding,
                                   .descriptorType = b.type,
                                   .descriptorCount = 1,
                                   .stageFlags = b.stages});
        sizes.push_back({b.type, kFramesInFlight});
    }
    VkDescriptorSetLayoutCreateInfo layout_info{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
        .bindingCount = static_cast<uint32_t>(layout_bindings.size()),
        .pBindings = layout_bindings.data()};
    VkDescriptorSetLayout layout;
    check(vkCreateDescriptorSetLayout(device_, &layout_info, nullptr, &layout),
          "vkCreateDescriptorSetLayout");
    layout_ = {device_, layout};

    VkDescriptorPoolCreateInfo pool_info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                         .maxSets = kFramesInFlight,
                                         .poolSizeCount = static_cast<uint32_t>(sizes.size()),
                                         .pPoolSizes = sizes.data()};
    VkDescriptorPool pool;
    check(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool), "vkCreateDescriptorPool");
    pool_ = {device_, pool};

    std::vector<VkDescriptorSetLayout> layouts(kFramesInFlight, layout);
    VkDescriptorSetAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                      .descriptorPool = pool,
                                      .descriptorSetCount = kFramesInFlight,
                                      .pSetLayouts = layouts.data()};
    sets_.resize(kFramesInFlight);
    check(vkAllocateDescriptorSets(device_, &alloc, sets_.data()), "vkAllocateDescriptorSets");

    for (const BindingDesc& b : bindings_)
        for (uint32_t frame = 0; frame < kFramesInFlight; ++frame) {
            if (b.type != VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER) {
                uniforms_.emplace_back();
                continue;
            }
            Buffer& buffer = uniforms_.emplace_back(
                make_host_buffer(ctx, b.uniform_size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT));
            std::memset(buffer.mapped, 0, b.uniform_size);
            VkDescriptorBufferInfo info{buffer, 0, b.uniform_size};
            VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                       .dstSet = sets_[frame],
                                       .dstBinding = b.binding,
                                       .descriptorCount = 1,
                                       .descriptorType = b.type,
                                       .pBufferInfo = &info};
            vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
        }
}

void DescriptorSets::write_image(uint32_t binding, VkImageView view, VkSampler sampler,
                                 VkImageLayout layout) {
    for (const BindingDesc& b : bindings_)
        if (b.binding == binding)
            for (uint32_t frame = 0; frame < kFramesInFlight; ++frame) {
                VkDescriptorImageInfo info{sampler, view, layout};
                VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                           .dstSet = sets_[frame],
                                           .dstBinding = binding,
                                           .descriptorCount = 1,
                                           .descriptorType = b.type,
                                           .pImageInfo = &info};
                vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
            }
}

void* DescriptorSets::uniform(uint32_t binding, uint32_t frame, size_t size) {
    for (size_t i = 0; i < bindings_.size(); ++i)
        if (bindings_[i].binding == binding && uniforms_[i * kFramesInFlight + frame].mapped) {
            if (size > bindings_[i].uniform_size)
                throw Error("a block of " + std::to_string(size) + " bytes written to binding " +
                            std::to_string(binding) + ", a uniform buffer of " +
                            std::to_string(bindings_[i].uniform_size));
            return uniforms_[i * kFramesInFlight + frame].mapped;
        }
    throw Error("binding " + std::to_string(binding) + " is not a uniform buffer");
}

} // namespace lit
