// The Vulkan instance, device and queue every sample runs on, plus the validation-message count.
#pragma once

#include "vk.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lit {

// What a run says when the Vulkan loader finds no driver, headless or in a window.
inline constexpr const char* kNoVulkanDriver =
    "no Vulkan driver found (Debian: apt-get install mesa-vulkan-drivers)";

struct ContextOptions {
    bool validation = false;                      // VK_LAYER_KHRONOS_validation + sync validation
    bool best_practices = false;                  // with validation: the layer's best practices too
    std::vector<const char*> instance_extensions; // e.g. what GLFW needs for a surface
    bool need_swapchain = false;
};

class Context {
public:
    explicit Context(const ContextOptions& options);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physical_device() const { return physical_device_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queue_family() const { return queue_family_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const std::string& device_name() const { return device_name_; }

    // Validation messages (warnings and errors) seen so far; any makes the sample fail.
    static int validation_messages() { return messages_.load(); }

    // The first memory type among `type_bits` with all of `wanted`: find_memory_type says
    // whether there is one, memory_type throws when there is none.
    std::optional<uint32_t> find_memory_type(uint32_t type_bits,
                                             VkMemoryPropertyFlags wanted) const;
    uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags wanted) const;

    // Records with `record` and submits, without waiting: for uploads and one-off work, not per
    // frame. The commands run after every earlier submission and before every later one (their
    // barriers order them against what reads their results), and `keep`, what they read (a
    // staging buffer, a pipeline), lives until they have finished. A sample's setup thus goes
    // on while lavapipe runs its uploads and compiles its compute shaders.
    void submit(const std::function<void(VkCommandBuffer)>& record,
                std::shared_ptr<const void> keep = nullptr) const;
    // Waits for everything submit() submitted, and releases what it kept.
    void wait_submitted() const;
    // submit() and wait_submitted(): for work whose results the host reads next.
    void submit_now(const std::function<void(VkCommandBuffer)>& record) const;

    // True when the queue family can present to `surface` (window mode).
    bool can_present(VkSurfaceKHR surface) const;

    UniqueCommandPool make_command_pool() const;
    UniqueFence make_fence(bool signalled) const;
    UniqueSemaphore make_semaphore() const;

private:
    static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                     VkDebugUtilsMessageTypeFlagsEXT,
                                                     const VkDebugUtilsMessengerCallbackDataEXT*,
                                                     void*);
    void release(); // the device, messenger and instance, each if made
    static inline std::atomic<int> messages_{0};
    static inline std::vector<std::string>* held_ = nullptr; // while the instance is created

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queue_family_ = 0;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    std::string device_name_;
    UniqueCommandPool upload_pool_;
    struct Submitted {
        VkCommandBuffer cmd;
        UniqueFence done;
        std::shared_ptr<const void> keep;
    };
    mutable std::vector<Submitted> submitted_;
};

} // namespace lit
