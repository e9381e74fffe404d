#include "overlay.hpp"

#include "descriptors.hpp"
#include "key_queue.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <algorithm>
#include <cstdio>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>
#include <imgui_internal.h> // ClosePopupToLevel
#include <sstream>

namespace lit {

namespace {

void check_backend(VkResult result) {
    if (result < 0)
        throw Error(std::string("imgui Vulkan backend: ") + to_string(result));
}

// LOAD keeps the main pass's picture underneath the panel. The dependency orders the panel's
// load and blending after the main pass's colour writes; the frame loop's own barrier after
// the pass orders whatever follows (readback, presentation).
UniqueRenderPass make_render_pass(VkDevice device, VkFormat format) {
    VkAttachmentDescription color{.format = format,
                                  .samples = VK_SAMPLE_COUNT_1_BIT,
                                  .loadOp = VK_ATTACHMENT_LOAD_OP_LOAD,
                                  .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                  .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                  .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                  .initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                  .finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS,
                                 .colorAttachmentCount = 1,
                                 .pColorAttachments = &ref};
    VkSubpassDependency after_main{.srcSubpass = VK_SUBPASS_EXTERNAL,
                                   .dstSubpass = 0,
                                   .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                   .dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                   .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                                   .dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                                                    VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT};
    VkRenderPassCreateInfo info{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO,
                                .attachmentCount = 1,
                                .pAttachments = &color,
                                .subpassCount = 1,
                                .pSubpasses = &subpass,
                                .dependencyCount = 1,
                                .pDependencies = &after_main};
    VkRenderPass pass;
    check(vkCreateRenderPass(device, &info, nullptr, &pass), "vkCreateRenderPass");
    return {device, pass};
}

// The backend needs one combined image sampler, for its font texture.
UniqueDescriptorPool make_pool(VkDevice device) {
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
    VkDescriptorPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                    .maxSets = 1,
                                    .poolSizeCount = 1,
                                    .pPoolSizes = &size};
    VkDescriptorPool pool;
    check(vkCreateDescriptorPool(device, &info, nullptr, &pool), "vkCreateDescriptorPool");
    return {device, pool};
}

static_assert(KeyEvent::Release == GLFW_RELEASE && KeyEvent::Press == GLFW_PRESS &&
              KeyEvent::Repeat == GLFW_REPEAT && GLFW_KEY_LAST < KeyEvent::kButton0 &&
              KeyEvent::kButton0 + KeyEvent::kButtons <= 512 &&
              GLFW_MOUSE_BUTTON_LAST < KeyEvent::kButtons &&
              ImGuiMouseButton_COUNT <= KeyEvent::kButtons);

// The window's own keys come out of the overlay's queue too, and go on once the frame that saw
// them is built, unless the panel took them: a Tab moves the typing to the next field, which
// becomes active in a later frame than the Tab's, and the key typed next is that field's.
Overlay::KeyListener g_listener = nullptr;
std::vector<KeyEvent> g_seen; // presses and repeats the next frame sees
// The mouse buttons as the queue has delivered them: Dear ImGui reads them once a frame, in
// place of the backend's, which are the buttons' state now.
bool g_buttons[KeyEvent::kButtons] = {};
KeyQueue g_keys([](const KeyEvent& e) {
    if (e.action == KeyEvent::Character)
        return ImGui_ImplGlfw_CharCallback(e.window, unsigned(e.key));
    if (e.key >= KeyEvent::kButton0) {
        g_buttons[e.key - KeyEvent::kButton0] = e.action == KeyEvent::Press;
        return;
    }
    ImGui_ImplGlfw_KeyCallback(e.window, e.key, e.scancode, e.action, e.mods);
    if (e.action != KeyEvent::Release)
        g_seen.push_back(e);
});

ImGuiSliderFlags slider_flags(const Param& p) {
    return ImGuiSliderFlags_AlwaysClamp | (p.logarithmic() ? ImGuiSliderFlags_Logarithmic : 0);
}

} // namespace

Overlay::Overlay(const Context& ctx, GLFWwindow* window, VkFormat format, Params& params,
                 std::string title, Start start)
    : ctx_(ctx), params_(params), title_(std::move(title)), visible_(start.visible),
      folded_(start.folded), camera_(start.camera),
      render_pass_(make_render_pass(ctx.device(), format)), pool_(make_pool(ctx.device())) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    imgui_ = [] { ImGui::DestroyContext(); };
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // no imgui.ini left in the learner's working directory
    io.LogFilename = nullptr;
    ImGui::StyleColorsDark();

    // The window's callbacks forward to the backend themselves (see the static members), so
    // they can keep input the panel takes away from the camera.
    ImGui_ImplGlfw_InitForVulkan(window, false);
    glfw_backend_ = [] { ImGui_ImplGlfw_Shutdown(); };
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = ctx.instance();
    info.PhysicalDevice = ctx.physical_device();
    info.Device = ctx.device();
    info.QueueFamily = ctx.queue_family();
    info.Queue = ctx.queue();
    info.DescriptorPool = pool_;
    // The backend keeps one vertex/index buffer pair per count and cycles through them once
    // per drawn panel; with one per frame in flight, a pair is reused only after the frame
    // that read it has signalled its fence.
    info.MinImageCount = kFramesInFlight;
    info.ImageCount = kFramesInFlight;
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = check_backend;
    ImGui_ImplVulkan_Init(&info, render_pass_);
    vulkan_backend_ = [device = ctx.device()] {
        vkDeviceWaitIdle(device); // a frame in flight may still read the backend's buffers
        ImGui_ImplVulkan_Shutdown();
    };
    ctx.submit_now([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
    before_edit_ = params_.values();
}

Overlay::~Overlay() = default;

void Overlay::set_targets(const std::vector<VkImageView>& views, VkExtent2D extent) {
    framebuffers_.clear();
    extent_ = extent;
    for (VkImageView view : views) {
        VkFramebufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
                                     .renderPass = render_pass_,
                                     .attachmentCount = 1,
                                     .pAttachments = &view,
                                     .width = extent.width,
                                     .height = extent.height,
                                     .layers = 1};
        VkFramebuffer framebuffer;
        check(vkCreateFramebuffer(ctx_.device(), &info, nullptr, &framebuffer),
              "vkCreateFramebuffer");
        framebuffers_.emplace_back(ctx_.device(), framebuffer);
    }
}

bool Overlay::wants_mouse(double x, double y) const {
    // Dear ImGui learns where the pointer is at the next frame; an event that comes with the
    // pointer just moved onto the panel (a scroll right after the move) is tested here.
    const bool over_panel = drawn_ && x >= rect_[0] && y >= rect_[1] && x < rect_[0] + rect_[2] &&
                            y < rect_[1] + rect_[3];
    return ImGui::GetIO().WantCaptureMouse || over_panel;
}

bool Overlay::wants_keyboard() const {
    return ImGui::GetIO().WantCaptureKeyboard;
}

bool Overlay::popup_open() const {
    return visible_ &&
           ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
}

Overlay::Requests Overlay::build(float frame_ms) {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    for (int b = 0; b < ImGuiMouseButton_COUNT; ++b)
        ImGui::GetIO().MouseDown[b] = g_buttons[b];
    // Draw to the swapchain's size exactly: during a resize the window (which the GLFW backend
    // reads) can already be larger than the images this frame draws into.
    ImGuiIO& io = ImGui::GetIO();
    if (io.DisplaySize.x > 0 && io.DisplaySize.y > 0)
        io.DisplayFramebufferScale = {float(extent_.width) / io.DisplaySize.x,
                                      float(extent_.height) / io.DisplaySize.y};
    ImGui::NewFrame();
    if (std::exchange(close_popups_, false) && !GImGui->OpenPopupStack.empty())
        ImGui::ClosePopupToLevel(0, true);
    shown_.clear();
    set_line_shown_.clear();
    Requests requests;
    drawn_ = visible_;
    tooltip_pending_ = false;
    if (drawn_)
        panel(frame_ms, requests);
    // A panel edit prints its NAME=VALUE lines as a key does, once it ends (the slider let go,
    // the typed value entered), not at every step of a drag.
    active_ = ImGui::IsAnyItemActive();
    if (!active_)
        report_edits();
    ImGui::Render();
    // An active widget took the frame's keys unless the mouse made it active (a click on a
    // slider as a key went down); the keyboard can, in the frame after a Tab.
    const bool panel_took =
        ImGui::GetIO().WantCaptureKeyboard ||
        (ImGui::IsAnyItemActive() && GImGui->ActiveIdSource != ImGuiInputSource_Mouse);
    const std::vector<std::string> before_keys = params_.values();
    for (const KeyEvent& e : std::exchange(g_seen, {}))
        if (g_listener && !panel_took)
            g_listener(e.window, e.key, e.action == KeyEvent::Repeat, e.mods);
    // What the keys changed they have printed: an edit under way does not print it again.
    const std::vector<std::string> after_keys = params_.values();
    for (size_t i = 0; i < after_keys.size() && i < before_edit_.size(); ++i)
        if (after_keys[i] != before_keys[i])
            before_edit_[i] = after_keys[i];
    g_keys.frame_built();
    return requests;
}

bool Overlay::needs_frames() const {
    return g_keys.waiting() || !g_seen.empty() || tooltip_pending_ || !injected_.empty() ||
           close_popups_;
}

void Overlay::report_edits() {
    if (std::exchange(edited_, false))
        params_.report_changes(before_edit_);
    before_edit_ = params_.values();
}

void Overlay::panel(float frame_ms, Requests& requests) {
    ImGui::SetNextWindowPos({10, 10}, ImGuiCond_FirstUseEver);
    // A window made smaller than the panel pushes the panel past its top-left corner, where it
    // would stay once the window is large again: when the window's size changes, it comes back
    // into view (at other times it stays where the user dragged it).
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    if ((display.x != display_[0] || display.y != display_[1]) && (rect_[0] < 0 || rect_[1] < 0))
        ImGui::SetNextWindowPos({std::max(rect_[0], 10.0f), std::max(rect_[1], 10.0f)});
    display_[0] = display.x, display_[1] = display.y;
    // No taller than the window below the panel's top (less a margin the size of the one
    // above): a longer panel scrolls rather than running past the window's bottom edge.
    ImGui::SetNextWindowSizeConstraints(
        {0, 0}, {display.x, std::max(display.y - std::max(rect_[1], 0.0f) - 10.0f, 50.0f)});
    if (std::exchange(folded_, false))
        ImGui::SetNextWindowCollapsed(true);
    else if (!injected_.empty())
        ImGui::SetNextWindowCollapsed(false);
    ImGui::SetNextWindowBgAlpha(0.85f);
    const bool open = ImGui::Begin(title_.c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    rect_[0] = pos.x, rect_[1] = pos.y, rect_[2] = size.x, rect_[3] = size.y;
    if (open) {
        // The line is there before the first frame time too: the panel, sized to what it held
        // the frame before, would cut its bottom off for a frame when the line came, the only
        // frame an idle window then draws.
        if (frame_ms > 0)
            ImGui::Text("%.2f ms per frame (%.0f fps)", frame_ms, 1000.0f / frame_ms);
        else
            ImGui::TextDisabled("measuring the frame time");
        ImGui::TextDisabled("H or F1 hides this panel");
        if (!params_.all().empty()) {
            ImGui::Separator();
            any_hovered_ = false;
            for (const Param& p : params_.all())
                widget(p);
            if (!any_hovered_)
                hovered_.clear();
        }
        // The keys are in the terminal too: folded away, they leave the scene more room.
        if (!params_.key_bindings().empty() && ImGui::CollapsingHeader("Keys")) {
            int id = 0;
            for (const KeyBinding& k : params_.key_bindings()) {
                ImGui::PushID(id++);
                if (ImGui::Button(k.label.c_str())) {
                    report_edits(); // a value typed in, the click ended its edit
                    params_.press(k);
                    before_edit_ = params_.values();
                }
                ImGui::PopID();
                ImGui::SameLine();
                ImGui::TextUnformatted(k.help.c_str());
            }
        }
        ImGui::Separator();
        if (camera_) {
            requests.reset_camera = ImGui::Button("Reset camera (R)");
            ImGui::SameLine();
        }
        requests.screenshot = ImGui::Button("Save PNG (F12)");

        // The way back to the command line: these options reproduce the current parameters,
        // headless or in a window.
        const std::string line = set_line();
        set_line_shown_ = line;
        if (line.empty()) {
            ImGui::TextDisabled("all parameters at their defaults");
        } else {
            ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24);
            ImGui::TextUnformatted(line.c_str());
            ImGui::PopTextWrapPos();
            if (ImGui::Button("Copy options")) {
                ImGui::SetClipboardText(line.c_str());
                std::printf("%s\n", line.c_str());
                std::fflush(stdout);
            }
        }
        if (!error_.empty())
            ImGui::TextColored({1.0f, 0.4f, 0.4f, 1.0f}, "%s", error_.c_str());
    }
    ImGui::End();
}

void Overlay::widget(const Param& p) {
    const std::string shown = Params::format(p);
    const char* label = p.name.c_str();
    // The widget edits a copy; an edited copy goes back as text (below).
    Param copy = p;
    float f = 0;
    int i = 0;
    bool b = false;
    glm::vec3 v{};
    bool changed = false;
    const char* kind = "";
    // A parameter this run ignores is shown, greyed out and not editable, with the reason.
    const std::string ignored = Params::ignored(p);
    ImGui::BeginDisabled(!ignored.empty());
    switch (p.kind) {
    case Param::Kind::Float:
        kind = "slider";
        f = *std::get<float*>(p.value);
        copy.value = &f;
        changed = ImGui::SliderFloat(label, &f, p.min, p.max, "%.3f", slider_flags(p));
        break;
    case Param::Kind::Int:
        kind = "int-slider";
        i = *std::get<int*>(p.value);
        copy.value = &i;
        changed = ImGui::SliderInt(label, &i, int(p.min), int(p.max), "%d", slider_flags(p));
        break;
    case Param::Kind::Bool:
        kind = "toggle";
        b = *std::get<bool*>(p.value);
        copy.value = &b;
        changed = ImGui::Checkbox(label, &b);
        break;
    case Param::Kind::Vec3:
        // Dragged, not a slider: a click, to select a field, leaves the value where it was (a
        // slider's put it where the click fell, a light up to 20 units away); a drag moves it a
        // two-thousandth of the range a pixel.
        kind = "vec3-drag";
        v = *std::get<glm::vec3*>(p.value);
        copy.value = &v;
        changed = ImGui::DragFloat3(label, &v.x, (p.max - p.min) / 2000.0f, p.min, p.max, "%.3f",
                                    ImGuiSliderFlags_AlwaysClamp);
        break;
    case Param::Kind::Color:
        kind = "colour-picker";
        v = *std::get<glm::vec3*>(p.value);
        copy.value = &v;
        changed = ImGui::ColorEdit3(label, &v.x, ImGuiColorEditFlags_Float);
        // A typed component out of range is clamped, as the sliders clamp theirs.
        v = glm::clamp(v, p.min, p.max);
        break;
    }
    ImGui::EndDisabled();
    // After half a second's hover over the widget or its label (at once, it covered the next
    // row as the pointer went by), wrapped to the panel's width.
    if (!p.help.empty() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        if (hovered_ != p.name)
            hovered_ = p.name, hovered_since_ = ImGui::GetTime();
        any_hovered_ = true;
        tooltip_pending_ = ImGui::GetTime() - hovered_since_ <= 0.5;
        if (!tooltip_pending_) {
            ImGui::BeginTooltip();
            ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24);
            ImGui::TextUnformatted(p.help.c_str());
            if (!ignored.empty())
                ImGui::Text("Ignored: %s.", ignored.c_str());
            ImGui::PopTextWrapPos();
            ImGui::EndTooltip();
        }
    }
    shown_.push_back({p.name, kind, shown});

    // One path for every edit, the mouse's and a test's injected one: the value as text,
    // through the same parse and range check as --set.
    std::string edit;
    if (changed)
        edit = Params::format(copy);
    if (auto it = injected_.find(p.name); it != injected_.end()) {
        edit = it->second;
        changed = true;
        injected_.erase(it);
    }
    if (changed && !ignored.empty()) {
        error_ = p.name + " is ignored: " + ignored;
    } else if (changed) {
        try {
            params_.set(p.name + "=" + edit);
            error_.clear();
            edited_ = true;
            shown_.back().value = Params::format(p); // as the next frame's widget shows it
        } catch (const UsageError& e) {
            error_ = e.what();
        }
    }
}

void Overlay::record(VkCommandBuffer cmd, uint32_t image) const {
    ImDrawData* data = ImGui::GetDrawData();
    if (!drawn_ || !data || image >= framebuffers_.size())
        return;
    VkRenderPassBeginInfo begin{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO,
                                .renderPass = render_pass_,
                                .framebuffer = framebuffers_[image],
                                .renderArea = {{0, 0}, extent_}};
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(data, cmd);
    vkCmdEndRenderPass(cmd);
}

void Overlay::inject(const std::string& assignment) {
    const auto eq = assignment.find('=');
    injected_[assignment.substr(0, eq)] =
        eq == std::string::npos ? std::string() : assignment.substr(eq + 1);
}

std::string Overlay::state() const {
    std::ostringstream s;
    if (!drawn_)
        s << "ui hidden\n";
    else
        s << "ui window " << rect_[0] << ' ' << rect_[1] << ' ' << rect_[2] << ' ' << rect_[3]
          << "\n";
    for (const Shown& w : shown_)
        s << "ui param " << w.name << ' ' << w.kind << ' ' << w.value << "\n";
    if (!set_line_shown_.empty())
        s << "ui set " << set_line_shown_ << "\n";
    if (!error_.empty())
        s << "ui error " << error_ << "\n";
    return s.str();
}

std::string Overlay::set_line() const {
    std::string line;
    for (const Param& p : params_.all()) {
        const std::string value = Params::format(p);
        if (value != p.default_text)
            line += (line.empty() ? "--set " : " --set ") + p.name + "=" + value;
    }
    return line;
}

void Overlay::mouse_button(GLFWwindow* window, int button, int action, int mods) {
    if (button >= 0 && button < KeyEvent::kButtons)
        g_keys.add({window, KeyEvent::kButton0 + button, 0, action, mods});
}

void Overlay::scroll(GLFWwindow* window, double dx, double dy) {
    ImGui_ImplGlfw_ScrollCallback(window, dx, dy);
}

void Overlay::listen_to_keys(KeyListener listener) {
    g_listener = listener;
}

void Overlay::key(GLFWwindow* window, int key, int scancode, int action, int mods) {
    g_keys.add({window, key, scancode, action, mods});
}

void Overlay::character(GLFWwindow* window, unsigned int c) {
    g_keys.add({window, int(c), 0, KeyEvent::Character, 0});
}

void Overlay::focus(GLFWwindow* window, int focused) {
    ImGui_ImplGlfw_WindowFocusCallback(window, focused);
}

void Overlay::cursor_enter(GLFWwindow* window, int entered) {
    ImGui_ImplGlfw_CursorEnterCallback(window, entered);
}

} // namespace lit
