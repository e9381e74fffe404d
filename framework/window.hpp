// A GLFW window, its Vulkan surface and swapchain.
#pragma once

#include "context.hpp"

#include <string>
#include <vector>

struct GLFWwindow;

namespace lit {

class Window {
public:
    // Throws Error if no window can be opened; `program` begins the line said at an X error.
    Window(const std::string& program, const std::string& title, VkExtent2D size);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    VkExtent2D framebuffer_size() const;
    // False while there is nothing to draw into or nothing would be seen: minimised (iconified,
    // which on X11 also unmaps the window), hidden, or a zero-size framebuffer.
    bool drawable() const;
    bool should_close() const;
    // Asks the X server about the window (a round trip). If it is gone, another client having
    // destroyed it, the process ends there with one line saying so, as at any X error.
    void check_exists() const;
    void request_close(); // what the window manager's close button does
    void set_title(const std::string& title);
    void set_size(VkExtent2D size);
    void hide();
    void show();

    static std::vector<const char*> instance_extensions();

private:
    GLFWwindow* window_ = nullptr;
};

// The window's surface; destroyed before the instance because it is declared after the Context.
class Surface {
public:
    Surface(const Context& ctx, const Window& window);
    ~Surface();
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;
    operator VkSurfaceKHR() const { return surface_; }

private:
    VkInstance instance_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
};

class Swapchain {
public:
    Swapchain(const Context& ctx, VkSurfaceKHR surface, VkPresentModeKHR mode);

    // (Re)creates the images for `size`; returns false while the window has no area
    // (minimised), when there is nothing to render into.
    bool resize(VkExtent2D size);

    VkSwapchainKHR handle() const { return swapchain_; }
    // The mode asked for, or FIFO when the surface does not offer it.
    VkPresentModeKHR present_mode() const { return mode_; }
    VkFormat format() const { return format_; }
    VkExtent2D extent() const { return extent_; }
    VkImage image(uint32_t i) const { return images_[i]; }
    VkImageView view(uint32_t i) const { return views_[i]; }
    uint32_t image_count() const { return uint32_t(images_.size()); }
    VkSemaphore render_done(uint32_t i) const { return render_done_[i]; }
    bool can_read_back() const { return readable_; }

private:
    const Context& ctx_;
    VkSurfaceKHR surface_;
    VkPresentModeKHR mode_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkColorSpaceKHR color_space_{};
    VkExtent2D extent_{};
    bool readable_ = false;
    UniqueSwapchain swapchain_;
    std::vector<VkImage> images_; // owned by the swapchain
    std::vector<UniqueImageView> views_;
    // Presentation waits on these, one per image, so none is reused while still pending.
    std::vector<UniqueSemaphore> render_done_;
};

} // namespace lit
