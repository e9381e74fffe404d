// The window's parameter overlay: a Dear ImGui panel generated from the sample's Params.
//
// Every parameter a sample declares becomes a widget (slider, colour picker, toggle), and every
// edit goes through Params::set, the same parse and range check as `--set`, so the command line
// and the overlay can never disagree. The panel is drawn onto the swapchain image after the
// sample's main pass, in a small render pass of its own (imgui 1.86's Vulkan backend needs a
// VkRenderPass); when hidden it records nothing, so the frame is exactly the headless one.
#pragma once

#include "context.hpp"
#include "params.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

struct GLFWwindow;

namespace lit {

class Overlay {
public:
    // What the panel's buttons asked for in this frame.
    struct Requests {
        bool reset_camera = false;
        bool screenshot = false;
    };

    struct Start {
        bool visible = true; // the panel is shown (H or F1 toggles it)
        bool folded = false; // folded to its title bar (a click on the arrow unfolds it)
        bool camera = true;  // it offers to reset the camera
    };
    Overlay(const Context& ctx, GLFWwindow* window, VkFormat format, Params& params,
            std::string title, Start start);
    ~Overlay();
    Overlay(const Overlay&) = delete;
    Overlay& operator=(const Overlay&) = delete;

    // Framebuffers for the swapchain's images; called whenever the swapchain is (re)created.
    void set_targets(const std::vector<VkImageView>& views, VkExtent2D extent);

    bool visible() const { return visible_; }
    void toggle() { visible_ = !visible_; }
    // True while the pointer, at window coordinates x, y, is over the panel or a widget is being
    // dragged or typed into: the camera and the window keys leave such input to the panel.
    bool wants_mouse(double x, double y) const;
    bool wants_keyboard() const;
    // A popup of the panel is open (a colour picker): Esc is the popup's, to close it.
    bool popup_open() const;
    // Closes the panel's popups at the next build (Dear ImGui closes one on Esc only with
    // keyboard navigation on, which would take the arrow keys from the light).
    void close_popups() { close_popups_ = true; }

    // Builds this frame's panel. Parameter edits are applied here, before the frame is recorded,
    // so the frame already shows them.
    Requests build(float frame_ms);
    // The panel needs frames whatever the input: events wait for them, a tooltip is yet to
    // show, an edit is to be injected or a popup closed.
    bool needs_frames() const;
    // A widget is being dragged or typed into: held still, it changes only by its caret's
    // blinking.
    bool in_use() const { return active_; }
    // Records the panel onto swapchain image `image`, which the main pass has left in
    // COLOR_ATTACHMENT_OPTIMAL; leaves it there, written at COLOR_ATTACHMENT_OUTPUT. Records
    // nothing when the panel was hidden at build().
    void record(VkCommandBuffer cmd, uint32_t image) const;

    // Input, forwarded from the window's GLFW callbacks. Key presses and repeats go on to the
    // listener after the frame that saw them is built, unless the panel took them.
    using KeyListener = void (*)(GLFWwindow* window, int key, bool repeat, int mods);
    static void listen_to_keys(KeyListener listener);
    static void mouse_button(GLFWwindow* window, int button, int action, int mods);
    static void scroll(GLFWwindow* window, double dx, double dy);
    static void key(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void character(GLFWwindow* window, unsigned int c);
    static void focus(GLFWwindow* window, int focused);
    static void cursor_enter(GLFWwindow* window, int entered);

    // The test hook (--script `ui NAME=VALUE`): at the next build, the parameter's widget
    // reports `value` as if the user had just entered it, and the edit takes the widget's path
    // (a folded panel unfolds for it).
    void inject(const std::string& assignment);
    bool injecting() const { return !injected_.empty(); }
    // What the panel showed at the last build, one line each: "ui window X Y W H" (or
    // "ui hidden"), then "ui param NAME KIND VALUE" per widget, "ui set OPTIONS" with the --set
    // options it offers (when any value is off its default), and "ui error TEXT" if an edit
    // was refused.
    std::string state() const;

private:
    struct Shown {
        std::string name, kind, value;
    };
    // Runs a backend's shutdown when the overlay goes, or when its constructor throws after
    // that backend was set up.
    struct Shutdown {
        std::function<void()> run;
        Shutdown() = default;
        Shutdown& operator=(std::function<void()> f) {
            run = std::move(f);
            return *this;
        }
        Shutdown(const Shutdown&) = delete;
        ~Shutdown() {
            if (run)
                run();
        }
    };

    void panel(float frame_ms, Requests& requests);
    // Prints the NAME=VALUE lines of the panel's edits since the last call.
    void report_edits();
    void widget(const Param& p);
    std::string set_line() const; // "--set a=1 --set b=on" for the values off their defaults

    const Context& ctx_;
    Params& params_;
    std::string title_;
    bool visible_;
    bool folded_; // at start, until the first build
    bool camera_;
    bool drawn_ = false; // visible at the last build
    UniqueRenderPass render_pass_;
    UniqueDescriptorPool pool_;
    std::vector<UniqueFramebuffer> framebuffers_;
    VkExtent2D extent_{};
    std::map<std::string, std::string> injected_; // parameter name -> value text
    std::vector<Shown> shown_;
    float rect_[4] = {};    // x, y, width, height of the panel at the last build
    float display_[2] = {}; // the window's size then
    std::string error_;     // the last refused edit
    bool close_popups_ = false;
    std::string hovered_; // the parameter whose widget the pointer is over, since hovered_since_
    double hovered_since_ = 0;
    bool any_hovered_ = false;
    bool tooltip_pending_ = false;         // hovered, with help not shown yet
    bool active_ = false;                  // a widget was active at the last build
    bool edited_ = false;                  // a widget changed a parameter since before_edit_
    std::vector<std::string> before_edit_; // the values when no widget was last active
    std::string set_line_shown_;
    // Declared last, so they run first: the Vulkan backend's objects go before the render pass
    // and descriptor pool they were made with.
    Shutdown imgui_, glfw_backend_, vulkan_backend_;
};

} // namespace lit
