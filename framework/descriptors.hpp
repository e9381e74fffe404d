// Descriptor sets with one copy per frame in flight, so a frame can update its uniforms while
// the previous frame is still being rendered.
#pragma once

#include "resources.hpp"

#include <cstring>
#include <vector>

namespace lit {

inline constexpr uint32_t kFramesInFlight = 2;

struct BindingDesc {
    uint32_t binding;
    VkDescriptorType type;
    VkShaderStageFlags stages;
    VkDeviceSize uniform_size = 0; // for uniform buffers: the block's size
};

class DescriptorSets {
public:
    DescriptorSets() = default;
    DescriptorSets(const Context& ctx, std::vector<BindingDesc> bindings);

    VkDescriptorSetLayout layout() const { return layout_; }
    VkDescriptorSet set(uint32_t frame) const { return sets_[frame]; }

    // Writes the uniform block at `binding` for the frame in flight `frame`.
    template <typename T>
    void update(uint32_t binding, uint32_t frame, const T& value) {
        std::memcpy(uniform(binding, frame, sizeof(T)), &value, sizeof(T));
    }

    // Points `binding` at an image (for every frame in flight).
    void write_image(uint32_t binding, VkImageView view, VkSampler sampler, VkImageLayout layout);

private:
    // The mapped buffer at `binding` for `frame`, checked to hold `size` bytes.
    void* uniform(uint32_t binding, uint32_t frame, size_t size);

    VkDevice device_ = VK_NULL_HANDLE;
    std::vector<BindingDesc> bindings_;
    UniqueDescriptorSetLayout layout_;
    UniqueDescriptorPool pool_;
    std::vector<VkDescriptorSet> sets_; // freed with the pool
    std::vector<Buffer> uniforms_;      // [binding index * kFramesInFlight + frame]
};

} // namespace lit
