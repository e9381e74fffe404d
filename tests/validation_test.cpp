// The validation-message counter that makes every sample run fail on any message: a deliberate
// misuse must be counted, and a correct use must not.
#include "context.hpp"
#include "descriptors.hpp"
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

// What the layer says as the instance is destroyed is counted too: a messenger left behind is
// reported as a leak by vkDestroyInstance, through the messenger given to vkCreateInstance.
TEST(Validation, ALeakReportedAtTheEndIsCounted) {
    int before = 0;
    {
        lit::Context ctx({.validation = true});
        before = lit::Context::validation_messages();
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(ctx.instance(), "vkCreateDebugUtilsMessengerEXT"));
        VkDebugUtilsMessengerCreateInfoEXT info{
            .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
            .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
            .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT,
            .pfnUserCallback = [](VkDebugUtilsMessageSeverityFlagBitsEXT,
                                  VkDebugUtilsMessageTypeFlagsEXT,
                                  const VkDebugUtilsMessengerCallbackDataEXT*,
                                  void*) -> VkBool32 { return VK_FALSE; }};
        VkDebugUtilsMessengerEXT leaked = VK_NULL_HANDLE;
        ASSERT_EQ(create(ctx.instance(), &info, nullptr, &leaked), VK_SUCCESS);
    }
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

// A uniform block is written into a buffer sized for it: a larger one is refused rather than
// written past the buffer's end.
TEST(Validation, AUniformBlockLargerThanItsBufferIsRefused) {
    lit::Context ctx({.validation = true});
    lit::DescriptorSets sets(
        ctx, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT, 16}});
    const int before = lit::Context::validation_messages();
    EXPECT_NO_THROW(sets.update(0, 0, glm::vec4(1.0f)));
    EXPECT_THROW(sets.update(0, 1, glm::mat4(1.0f)), lit::Error);
    EXPECT_EQ(lit::Context::validation_messages(), before);
}
