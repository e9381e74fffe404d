#include "context.hpp"

#include <cstdio>
#include <cstring>

namespace lit {

const char* to_string(VkResult result) {
    switch (result) {
#define LIT_CASE(name)                                                                             \
    case name:                                                                                     \
        return #name;
        LIT_CASE(VK_SUCCESS)
        LIT_CASE(VK_NOT_READY)
        LIT_CASE(VK_TIMEOUT)
        LIT_CASE(VK_INCOMPLETE)
        LIT_CASE(VK_SUBOPTIMAL_KHR)
        LIT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        LIT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        LIT_CASE(VK_ERROR_INITIALIZATION_FAILED)
        LIT_CASE(VK_ERROR_DEVICE_LOST)
        LIT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        LIT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        LIT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        LIT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        LIT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        LIT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        LIT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        LIT_CASE(VK_ERROR_SURFACE_LOST_KHR)
        LIT_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        LIT_CASE(VK_ERROR_OUT_OF_DATE_KHR)
        LIT_CASE(VK_ERROR_FRAGMENTED_POOL)
        LIT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
        LIT_CASE(VK_ERROR_FRAGMENTATION)
        LIT_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        LIT_CASE(VK_PIPELINE_COMPILE_REQUIRED)
        LIT_CASE(VK_ERROR_UNKNOWN)
#undef LIT_CASE
    default:
        return "VkResult error";
    }
}

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool has_layer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    for (const auto& layer : layers)
        if (std::strcmp(layer.layerName, name) == 0)
            return true;
    return false;
}

// The suite needs Vulkan 1.3's dynamic rendering and synchronization2; anything older is skipped.
bool suitable(VkPhysicalDevice device) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(device, &props);
    if (props.apiVersion < VK_API_VERSION_1_3)
        return false;
    VkPhysicalDeviceVulkan13Features v13{.sType =
                                             VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2,
                                       .pNext = &v13};
    vkGetPhysicalDeviceFeatures2(device, &features);
    return v13.dynamicRendering && v13.synchronization2;
}

} // namespace

VKAPI_ATTR VkBool32 VKAPI_CALL Context::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void*) {
    const char* level =
        severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning";
    // The message ID leads the line, so a test can tell which check spoke (the test harness
    // compares it with tests/best_practices_allowed.txt).
    const std::string line = std::string("validation ") + level + " [" +
                             (data->pMessageIdName ? data->pMessageIdName : "no id") +
                             "]: " + data->pMessage + "\n";
    if (held_) {
        held_->push_back(line);
    } else {
        ++messages_;
        std::fputs(line.c_str(), stderr);
    }
    return VK_FALSE;
}

Context::Context(const ContextOptions& options) {
    try {
        if (options.validation && !has_layer(kValidationLayer))
            throw Error(std::string(kValidationLayer) +
                        " is not installed (Debian: apt-get install vulkan-validationlayers)");

        std::vector<const char*> extensions = options.instance_extensions;
        if (options.validation) {
            extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
            extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
        }

        // Synchronization validation is what catches a missing barrier; core validation alone
        // does not. Best practices are opt-in: they flag legal but questionable use, and the
        // vendor-specific ones (ARM, AMD, NVIDIA) stay off, as lavapipe is none of those GPUs.
        VkValidationFeatureEnableEXT enables[] = {
            VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT,
            VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT};
        VkValidationFeaturesEXT features{.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT,
                                         .enabledValidationFeatureCount =
                                             options.best_practices ? 2u : 1u,
                                         .pEnabledValidationFeatures = enables};
        // What is said while the instance is created is held: without a driver the one-line
        // error names the problem, and the loader's account of it is left out. (Held through a
        // member set only meanwhile: the layer keeps this messenger for vkDestroyInstance too.)
        std::vector<std::string> held;
        VkDebugUtilsMessengerCreateInfoEXT messenger_info{
            .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
            .pNext = &features,
            .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
            .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
            .pfnUserCallback = on_message};

        VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
                              .pApplicationName = "lit",
                              .apiVersion = VK_API_VERSION_1_3};
        VkInstanceCreateInfo instance_info{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                                           .pNext = options.validation ? &messenger_info : nullptr,
                                           .pApplicationInfo = &app,
                                           .enabledLayerCount = options.validation ? 1u : 0u,
                                           .ppEnabledLayerNames = &kValidationLayer,
                                           .enabledExtensionCount =
                                               static_cast<uint32_t>(extensions.size()),
                                           .ppEnabledExtensionNames = extensions.data()};
        held_ = &held;
        VkResult created = vkCreateInstance(&instance_info, nullptr, &instance_);
        held_ = nullptr;
        if (created == VK_ERROR_INCOMPATIBLE_DRIVER)
            throw Error(kNoVulkanDriver);
        messages_ += int(held.size());
        for (const std::string& line : held)
            std::fputs(line.c_str(), stderr);
        check(created, "vkCreateInstance");

        if (options.validation) {
            auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
            messenger_info.pNext = nullptr;
            check(create(instance_, &messenger_info, nullptr, &messenger_),
                  "vkCreateDebugUtilsMessengerEXT");
        }

        uint32_t count = 0;
        vkEnumeratePhysicalDevices(instance_, &count, nullptr);
        std::vector<VkPhysicalDevice> devices(count);
        vkEnumeratePhysicalDevices(instance_, &count, devices.data());
        for (VkPhysicalDevice candidate : devices)
            if (suitable(candidate)) {
                physical_device_ = candidate;
                break;
            }
        if (physical_device_ == VK_NULL_HANDLE)
            throw Error(count == 0 ? "no Vulkan device found"
                                   : "no Vulkan 1.3 device with dynamic rendering found");
        vkGetPhysicalDeviceProperties(physical_device_, &properties_);
        vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_);
        device_name_ = properties_.deviceName;

        // One queue for graphics, compute and transfer keeps every sample's sync single-queue.
        vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &count, nullptr);
        std::vector<VkQueueFamilyProperties> families(count);
        vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &count, families.data());
        queue_family_ = UINT32_MAX;
        for (uint32_t i = 0; i < count; ++i)
            if ((families[i].queueFlags & (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT)) ==
                (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT)) {
                queue_family_ = i;
                break;
            }
        if (queue_family_ == UINT32_MAX)
            throw Error(std::string(device_name_) + " has no graphics+compute queue");

        VkPhysicalDeviceFeatures available;
        vkGetPhysicalDeviceFeatures(physical_device_, &available);
        VkPhysicalDeviceVulkan13Features v13{
            .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
            .synchronization2 = VK_TRUE,
            .dynamicRendering = VK_TRUE,
            // glslang's Vulkan 1.3 SPIR-V declares compute workgroup sizes with LocalSizeId.
            .maintenance4 = VK_TRUE};
        VkPhysicalDeviceFeatures2 features2{
            .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2,
            .pNext = &v13,
            .features = {.fillModeNonSolid = available.fillModeNonSolid,
                         .samplerAnisotropy = available.samplerAnisotropy}};
        float priority = 1.0f;
        VkDeviceQueueCreateInfo queue_info{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                           .queueFamilyIndex = queue_family_,
                                           .queueCount = 1,
                                           .pQueuePriorities = &priority};
        const char* swapchain_ext = VK_KHR_SWAPCHAIN_EXTENSION_NAME;
        VkDeviceCreateInfo device_info{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
                                       .pNext = &features2,
                                       .queueCreateInfoCount = 1,
                                       .pQueueCreateInfos = &queue_info,
                                       .enabledExtensionCount = options.need_swapchain ? 1u : 0u,
                                       .ppEnabledExtensionNames = &swapchain_ext};
        check(vkCreateDevice(physical_device_, &device_info, nullptr, &device_), "vkCreateDevice");
        vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
        upload_pool_ = make_command_pool();
    } catch (...) {
        // The members are destroyed as the exception leaves; the handles are not members that
        // destroy themselves.
        release();
        throw;
    }
}

Context::~Context() {
    release();
}

void Context::release() {
    if (device_) {
        vkDeviceWaitIdle(device_);
        submitted_.clear(); // the command buffers go with their pool
        upload_pool_.reset();
        vkDestroyDevice(std::exchange(device_, VK_NULL_HANDLE), nullptr);
    }
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(instance_, std::exchange(messenger_, VK_NULL_HANDLE), nullptr);
    }
    if (instance_)
        vkDestroyInstance(std::exchange(instance_, VK_NULL_HANDLE), nullptr);
}

std::optional<uint32_t> Context::find_memory_type(uint32_t type_bits,
                                                  VkMemoryPropertyFlags wanted) const {
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
        if ((type_bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & wanted) == wanted)
            return i;
    return std::nullopt;
}

uint32_t Context::memory_type(uint32_t type_bits, VkMemoryPropertyFlags wanted) const {
    if (std::optional<uint32_t> type = find_memory_type(type_bits, wanted))
        return *type;
    throw Error("no Vulkan memory type with the required properties");
}

void Context::submit(const std::function<void(VkCommandBuffer)>& record,
                     std::shared_ptr<const void> keep) const {
    VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                      .commandPool = upload_pool_,
                                      .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                      .commandBufferCount = 1};
    VkCommandBuffer cmd;
    check(vkAllocateCommandBuffers(device_, &alloc, &cmd), "vkAllocateCommandBuffers");
    try {
        VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                       .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
        vkBeginCommandBuffer(cmd, &begin);
        record(cmd);
        vkEndCommandBuffer(cmd);
        UniqueFence fence = make_fence(false);
        submitted_.reserve(submitted_.size() + 1); // nothing after the submit may throw
        VkSubmitInfo submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
                            .commandBufferCount = 1,
                            .pCommandBuffers = &cmd};
        check(vkQueueSubmit(queue_, 1, &submit, fence), "one-off submit");
        submitted_.push_back({cmd, std::move(fence), std::move(keep)});
    } catch (...) {
        // Not submitted. What `keep` holds, and what the caller unwinds, may still be in use by
        // the submits before this one: they end before it goes.
        vkFreeCommandBuffers(device_, upload_pool_, 1, &cmd);
        vkQueueWaitIdle(queue_);
        throw;
    }
}

void Context::wait_submitted() const {
    std::vector<VkFence> fences;
    for (const Submitted& s : submitted_)
        fences.push_back(s.done);
    const VkResult result = fences.empty() ? VK_SUCCESS
                                           : vkWaitForFences(device_, uint32_t(fences.size()),
                                                             fences.data(), VK_TRUE, UINT64_MAX);
    check(result, "waiting for one-off submits");
    for (const Submitted& s : submitted_)
        vkFreeCommandBuffers(device_, upload_pool_, 1, &s.cmd);
    submitted_.clear();
}

void Context::submit_now(const std::function<void(VkCommandBuffer)>& record) const {
    submit(record);
    wait_submitted();
}

bool Context::can_present(VkSurfaceKHR surface) const {
    VkBool32 supported = VK_FALSE;
    vkGetPhysicalDeviceSurfaceSupportKHR(physical_device_, queue_family_, surface, &supported);
    return supported == VK_TRUE;
}

UniqueCommandPool Context::make_command_pool() const {
    VkCommandPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                 .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                 .queueFamilyIndex = queue_family_};
    VkCommandPool pool;
    check(vkCreateCommandPool(device_, &info, nullptr, &pool), "vkCreateCommandPool");
    return {device_, pool};
}

UniqueFence Context::make_fence(bool signalled) const {
    VkFenceCreateInfo info{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO,
                           .flags =
                               signalled ? VkFenceCreateFlags(VK_FENCE_CREATE_SIGNALED_BIT) : 0u};
    VkFence fence;
    check(vkCreateFence(device_, &info, nullptr, &fence), "vkCreateFence");
    return {device_, fence};
}

UniqueSemaphore Context::make_semaphore() const {
    VkSemaphoreCreateInfo info{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore semaphore;
    check(vkCreateSemaphore(device_, &info, nullptr, &semaphore), "vkCreateSemaphore");
    return {device_, semaphore};
}

} // namespace lit
