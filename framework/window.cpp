#include "window.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>
#include <unistd.h>

namespace lit {

namespace {

std::string glfw_error() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown GLFW error";
}

// Xlib's own handlers print several lines and exit at an error on the window (another client
// destroyed it, say) and when the connection to the server breaks. Neither can be carried on
// from (GLFW would go on with what a failed request left unset), so these also end the process,
// saying why in one line.
std::string g_program;

[[noreturn]] void end_for_x(const std::string& why) {
    std::fflush(stdout);
    std::fprintf(stderr, "%s: error: %s\n", g_program.c_str(), why.c_str());
    _exit(1);
}

int end_at_x_error(Display* display, XErrorEvent* event) {
    char text[160] = {};
    XGetErrorText(display, event->error_code, text, sizeof text);
    const bool gone = event->error_code == BadWindow || event->error_code == BadDrawable;
    end_for_x(std::string("the X server refused a request") + (gone ? " on the window" : "") +
              " (" + text + ", request " + std::to_string(event->request_code) + ")" +
              (gone ? ": another client may have destroyed it" : ""));
}

int end_at_x_connection_lost(Display* display) {
    end_for_x(std::string("the connection to the X server ") + DisplayString(display) +
              " broke (the server ended, or a client killed this one)");
}

} // namespace

Window::Window(const std::string& program, const std::string& title, VkExtent2D size) {
    if (!glfwInit())
        throw Error("cannot open a window: " + glfw_error());
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw Error("cannot open a window: GLFW finds no Vulkan loader");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    window_ = glfwCreateWindow(int(size.width), int(size.height), title.c_str(), nullptr, nullptr);
    if (!window_) {
        std::string why = glfw_error();
        glfwTerminate();
        throw Error("cannot open a window: " + why);
    }
    if (glfwGetX11Display()) {
        g_program = program;
        XSetErrorHandler(end_at_x_error);
        XSetIOErrorHandler(end_at_x_connection_lost); // SIGPIPE is ignored (lit::run)
    }
}

void Window::check_exists() const {
    if (Display* display = glfwGetX11Display()) {
        XWindowAttributes attributes;
        XGetWindowAttributes(display, glfwGetX11Window(window_), &attributes);
    }
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

VkExtent2D Window::framebuffer_size() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
}

bool Window::drawable() const {
    const VkExtent2D size = framebuffer_size();
    return size.width > 0 && size.height > 0 && glfwGetWindowAttrib(window_, GLFW_VISIBLE) &&
           !glfwGetWindowAttrib(window_, GLFW_ICONIFIED);
}

bool Window::should_close() const {
    return glfwWindowShouldClose(window_);
}

void Window::request_close() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

void Window::set_size(VkExtent2D size) {
    glfwSetWindowSize(window_, int(size.width), int(size.height));
}

void Window::hide() {
    glfwHideWindow(window_);
}

void Window::show() {
    glfwShowWindow(window_);
}

void Window::set_title(const std::string& title) {
    glfwSetWindowTitle(window_, title.c_str());
}

std::vector<const char*> Window::instance_extensions() {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (names)
        return {names, names + count};
    // GLFW has no surface extensions to ask for. Without VK_KHR_surface there is no driver at
    // all (the loader lists only what drivers provide), which headless runs report this way.
    const std::string why = glfw_error();
    uint32_t n = 0;
    vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr);
    std::vector<VkExtensionProperties> available(n);
    vkEnumerateInstanceExtensionProperties(nullptr, &n, available.data());
    const bool surface = std::any_of(available.begin(), available.end(), [](const auto& e) {
        return std::string_view(e.extensionName) == VK_KHR_SURFACE_EXTENSION_NAME;
    });
    throw Error(surface ? "cannot open a window: " + why : kNoVulkanDriver);
}

Surface::Surface(const Context& ctx, const Window& window) : instance_(ctx.instance()) {
    check(glfwCreateWindowSurface(instance_, window.handle(), nullptr, &surface_),
          "glfwCreateWindowSurface");
    if (!ctx.can_present(surface_)) {
        vkDestroySurfaceKHR(instance_, surface_, nullptr);
        throw Error(ctx.device_name() + " cannot present to this window");
    }
}

Surface::~Surface() {
    vkDestroySurfaceKHR(instance_, surface_, nullptr);
}

Swapchain::Swapchain(const Context& ctx, VkSurfaceKHR surface, VkPresentModeKHR mode)
    : ctx_(ctx), surface_(surface), mode_(mode) {
    uint32_t count = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), surface, &count, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(count);
    vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), surface, &count, formats.data());
    if (formats.empty())
        throw Error("the window surface offers no formats");
    // A UNORM format shows the shader's output values unchanged, exactly as the headless PNG
    // stores them, so a window frame and a headless frame can be compared.
    format_ = formats[0].format;
    color_space_ = formats[0].colorSpace;
    for (const auto& f : formats)
        if (f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) {
            format_ = f.format;
            color_space_ = f.colorSpace;
            break;
        }

    vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physical_device(), surface, &count, nullptr);
    std::vector<VkPresentModeKHR> modes(count);
    vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physical_device(), surface, &count, modes.data());
    if (std::find(modes.begin(), modes.end(), mode_) == modes.end())
        mode_ = VK_PRESENT_MODE_FIFO_KHR; // the one mode every surface supports
}

bool Swapchain::resize(VkExtent2D size) {
    VkSurfaceCapabilitiesKHR caps;
    check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physical_device(), surface_, &caps),
          "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
    VkExtent2D extent = caps.currentExtent.width != UINT32_MAX ? caps.currentExtent : size;
    extent.width = std::clamp(extent.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height =
        std::clamp(extent.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    if (extent.width == 0 || extent.height == 0)
        return false;

    uint32_t image_count = caps.minImageCount + 1;
    if (caps.maxImageCount)
        image_count = std::min(image_count, caps.maxImageCount);
    readable_ = caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    // The frame is opaque: shown as it is where the surface allows, else as the compositor does
    // (some Wayland compositors offer only the alpha modes or inherit).
    VkCompositeAlphaFlagBitsKHR alpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    for (VkCompositeAlphaFlagBitsKHR bit :
         {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
          VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR, VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
        if (caps.supportedCompositeAlpha & bit) {
            alpha = bit;
            break;
        }
    VkSwapchainKHR old = swapchain_;
    VkSwapchainCreateInfoKHR info{
        .sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR,
        .surface = surface_,
        .minImageCount = image_count,
        .imageFormat = format_,
        .imageColorSpace = color_space_,
        .imageExtent = extent,
        .imageArrayLayers = 1,
        .imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                      (readable_ ? VkImageUsageFlags(VK_IMAGE_USAGE_TRANSFER_SRC_BIT) : 0u),
        .imageSharingMode = VK_SHARING_MODE_EXCLUSIVE,
        .preTransform = caps.currentTransform,
        .compositeAlpha = alpha,
        .presentMode = mode_,
        .clipped = VK_TRUE,
        .oldSwapchain = old};
    VkSwapchainKHR created;
    check(vkCreateSwapchainKHR(ctx_.device(), &info, nullptr, &created), "vkCreateSwapchainKHR");
    // The caller has waited for the device to be idle, so the old images are no longer in use.
    views_.clear();
    render_done_.clear();
    swapchain_ = {ctx_.device(), created};
    extent_ = extent;

    vkGetSwapchainImagesKHR(ctx_.device(), created, &image_count, nullptr);
    images_.resize(image_count);
    vkGetSwapchainImagesKHR(ctx_.device(), created, &image_count, images_.data());
    for (VkImage image : images_) {
        VkImageViewCreateInfo view{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                                   .image = image,
                                   .viewType = VK_IMAGE_VIEW_TYPE_2D,
                                   .format = format_,
                                   .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}};
        VkImageView handle;
        check(vkCreateImageView(ctx_.device(), &view, nullptr, &handle), "vkCreateImageView");
        views_.emplace_back(ctx_.device(), handle);
        render_done_.push_back(ctx_.make_semaphore());
    }
    return true;
}

} // namespace lit
