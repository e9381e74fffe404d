// The validation-message counter that makes every sample run fail on any message: a deliberate
// misuse must be counted, and a correct use must not.
#include "context.hpp"
#include "resources.hpp"
#include "texture.hpp"

#include <gtest/gtest.h>

TEST(Validation, CorrectUseIsSilent) {
    lit::Context ctx({.validation = true});
    const int before = lit::Context::validation_messages();
    lit::Buffer buffer = lit::make_host_buffer(ctx, 256, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    EXPECT_EQ(lit::Context::validation_messages(), before);
}

TEST(Validation, MisuseIsCounted) {
    lit::Context ctx({.validation = true});
    const int before = lit::Context::validation_messages();
    // A buffer of size 0 breaks VUID-VkBufferCreateInfo-size-00912.
    VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                            .size = 0,
                            .usage = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT};
    VkBuffer buffer = VK_NULL_HANDLE;
    if (vkCreateBuffer(ctx.device(), &info, nullptr, &buffer) == VK_SUCCESS)
        vkDestroyBuffer(ctx.device(), buffer, nullptr);
    EXPECT_GT(lit::Context::validation_messages(), before);
}

TEST(Validation, BestPracticesAreCountedWhenAsked) {
    lit::Context ctx({.validation = true, .best_practices = true});
    const int before = lit::Context::validation_messages();
    // 256 bytes in a VkDeviceMemory of its own: UNASSIGNED-BestPractices-vkAllocateMemory-small-
    // allocation, which CorrectUseIsSilent shows plain validation does not report.
    lit::Buffer buffer = lit::make_host_buffer(ctx, 256, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    EXPECT_GT(lit::Context::validation_messages(), before);
}

TEST(Validation, TextureUploadWithMipsIsSilent) {
    lit::Context ctx({.validation = true});
    const int before = lit::Context::validation_messages();
    {
        lit::ImageData pixels{37, 20, std::vector<uint8_t>(37 * 20 * 4, 200)}; // odd sizes
        lit::Image texture = lit::make_texture(ctx, pixels);
        lit::UniqueSampler sampler = lit::make_sampler(ctx);
        EXPECT_EQ(texture.desc.mip_levels, 6u); // 37x20, 18x10, 9x5, 4x2, 2x1, 1x1
        ctx.wait_submitted();                   // the upload has run: the texture may go
    }
    EXPECT_EQ(lit::Context::validation_messages(), before);
}
