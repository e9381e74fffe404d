#include "app.hpp"

#include "image_io.hpp"
#include "window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <unistd.h>

namespace lit {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Renderer and Frame

Renderer::Renderer(const Context& ctx, TargetFormats formats)
    : ctx_(ctx), formats_(formats),
      scene_(ctx,
             {{LIT_BINDING_SCENE, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, sizeof(gpu::Scene)}}) {}

Pipeline Renderer::pipeline(const PipelineDesc& desc) const {
    return make_pipeline(ctx_, formats_, scene_.layout(), desc);
}

VkRect2D Frame::column(uint32_t i, uint32_t n) const {
    const uint32_t x0 = extent.width * i / n, x1 = extent.width * (i + 1) / n;
    return {{int32_t(x0), 0}, {x1 - x0, extent.height}};
}

void Frame::viewport(VkRect2D area) const {
    VkViewport vp{.x = float(area.offset.x),
                  .y = float(area.offset.y + int32_t(area.extent.height)),
                  .width = float(area.extent.width),
                  .height = -float(area.extent.height),
                  .minDepth = 0,
                  .maxDepth = 1};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &area);
}

void Frame::bind(const Pipeline& pipeline) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.layout, LIT_SET_SCENE, 1,
                            &scene_set, 0, nullptr);
}

void Frame::push(const Pipeline& pipeline, const glm::mat4& model, float viewport_aspect) const {
    gpu::Draw draw{camera.projection(viewport_aspect) * camera.view() * model, model};
    vkCmdPushConstants(cmd, pipeline.layout,
                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(draw),
                       &draw);
}

namespace {

// ---------------------------------------------------------------------------------------------
// Command line

struct Options {
    bool help = false;
    bool headless = false;
    bool validation = false;
    bool stats = false;
    std::optional<fs::path> output;
    VkExtent2D size{}; // the sample's own unless --size
    std::optional<uint64_t> frames;
    std::optional<float> time;
    std::vector<std::string> sets; // already validated against the sample's parameters
    std::vector<std::pair<std::string, std::string>> sample_options; // (flag, value)
};

constexpr uint32_t kMaxSide = 16384;

const char* kUsage = R"(Options:
  --headless          render offscreen, without a window (the default when there is no display)
  --output PATH       write the last frame to PATH (PNG, or any format OpenImageIO writes);
                      headless default: ./<sample>.png
  --size WxH          frame size in pixels (default 800x600 or the sample's own; 1..16384)
  --frames N          render N frames, keep the last (headless default 1; a window closes
                      after N frames)
  --time SECONDS      fixed animation time, so a frame is reproducible (headless default 0)
  --set NAME=VALUE    set a parameter (repeatable; see Parameters below)
  --validation        enable VK_LAYER_KHRONOS_validation with synchronization validation;
                      any message makes the sample exit with status 3
  --stats             after the last frame, print resident memory and live Vulkan objects,
                      after warm-up (a tenth of the frames) and at the end
  --help              show this help
Exit status: 0 success, 1 runtime failure, 2 bad command line, 3 validation messages.
)";

const char* kWindowKeys = R"(Window controls:
  left drag           orbit the camera around its target
  right or shift drag pan
  scroll              zoom
  R                   reset the camera
  Esc                 quit
)";

template <typename T>
T parse_number(const std::string& option, const std::string& text) {
    T value{};
    auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (err != std::errc() || end != text.data() + text.size())
        throw UsageError(option + " " + text + ": not a valid number");
    return value;
}

VkExtent2D parse_size(const std::string& text) {
    const auto x = text.find('x');
    if (x == std::string::npos)
        throw UsageError("--size " + text + ": expected WxH, e.g. 800x600");
    const auto w = parse_number<int64_t>("--size", text.substr(0, x));
    const auto h = parse_number<int64_t>("--size", text.substr(x + 1));
    if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide)
        throw UsageError("--size " + text + ": each side must be 1.." + std::to_string(kMaxSide));
    return {uint32_t(w), uint32_t(h)};
}

Options parse(int argc, char** argv, Params& params, VkExtent2D default_size) {
    Options o;
    o.size = default_size;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                throw UsageError(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h") {
            o.help = true;
        } else if (arg == "--headless") {
            o.headless = true;
        } else if (arg == "--validation") {
            o.validation = true;
        } else if (arg == "--stats") {
            o.stats = true;
        } else if (arg == "--output") {
            const std::string path = value();
            if (path.empty())
                throw UsageError("--output needs a file name");
            o.output = path;
        } else if (arg == "--size") {
            o.size = parse_size(value());
        } else if (arg == "--frames") {
            const std::string text = value();
            const auto n = parse_number<int64_t>(arg, text);
            if (n < 1)
                throw UsageError("--frames " + text + ": must be at least 1");
            o.frames = uint64_t(n);
        } else if (arg == "--time") {
            const std::string text = value();
            char* end = nullptr;
            const float t = std::strtof(text.c_str(), &end);
            if (text.empty() || *end != '\0' || !std::isfinite(t))
                throw UsageError("--time " + text + ": not a valid number of seconds");
            o.time = t;
        } else if (arg == "--set") {
            o.sets.push_back(value());
            params.set(o.sets.back());
        } else if (const SampleOption* option = params.find_option(arg)) {
            *option->value = value();
            o.sample_options.emplace_back(arg, *option->value);
        } else {
            throw UsageError("unknown option '" + arg + "'");
        }
    }
    return o;
}

bool has_display() {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return (x11 && *x11) || (wayland && *wayland);
}

// SIGINT/SIGTERM end the frame loop, so the sample still exits through its destructors.
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) {
    g_stop = true;
}

// ---------------------------------------------------------------------------------------------
// Frame recording shared by both targets

struct Target {
    VkImage color;
    VkImageView color_view;
    VkImage depth;
    VkImageView depth_view;
    VkExtent2D extent;
};

constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

struct FrameSlot {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    UniqueFence done;
    UniqueSemaphore acquired; // window only
};

class Loop {
public:
    Loop(const Context& ctx, Renderer& renderer, Sample& sample, std::optional<float> fixed_time)
        : ctx_(ctx), renderer_(renderer), sample_(sample), fixed_time_(fixed_time),
          pool_(ctx.make_command_pool()) {
        VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                          .commandPool = pool_,
                                          .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                          .commandBufferCount = 1};
        for (FrameSlot& slot : slots_) {
            check(vkAllocateCommandBuffers(ctx.device(), &alloc, &slot.cmd),
                  "vkAllocateCommandBuffers");
            slot.done = ctx.make_fence(true);
            slot.acquired = ctx.make_semaphore();
        }
        start_ = std::chrono::steady_clock::now();
    }

    FrameSlot& begin_slot() {
        FrameSlot& slot = slots_[number_ % kFramesInFlight];
        VkFence fence = slot.done;
        check(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
        return slot;
    }

    // Records one frame into `slot.cmd`. With `readback`, the finished colour image is copied
    // into it; `present` leaves the image ready for presentation.
    void record(FrameSlot& slot, const Target& target, const Buffer* readback, bool present) {
        const uint32_t index = uint32_t(number_ % kFramesInFlight);
        VkCommandBuffer cmd = slot.cmd;
        vkResetCommandBuffer(cmd, 0);
        VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                       .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
        check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");

        const float seconds =
            std::chrono::duration<float>(std::chrono::steady_clock::now() - start_).count();
        scene_.eye = glm::vec4(sample_.camera.eye(), 1);
        scene_.time = glm::vec4(fixed_time_.value_or(seconds), 0, 0, 0);
        Frame frame{cmd,           index,          number_, scene_.time.x,
                    target.extent, sample_.camera, scene_,  renderer_.scene_sets().set(index)};
        sample_.prepare(frame);

        // The previous frame may still write (or copy from) these images: the barriers order
        // this frame's writes after it. Old contents are discarded (UNDEFINED) and cleared.
        barrier(cmd, {.image = target.color,
                      .src_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT |
                                   VK_PIPELINE_STAGE_2_COPY_BIT,
                      .src_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                      .dst_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      .dst_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                      .new_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
        const VkPipelineStageFlags2 depth_stages = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                                   VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
        barrier(cmd, {.image = target.depth,
                      .aspect = VK_IMAGE_ASPECT_DEPTH_BIT,
                      .src_stage = depth_stages,
                      .src_access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                      .dst_stage = depth_stages,
                      .dst_access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                      .new_layout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL});

        const glm::vec3 bg = sample_.background;
        VkRenderingAttachmentInfo color{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                        .imageView = target.color_view,
                                        .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                        .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                        .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                        .clearValue = {.color = {{bg.r, bg.g, bg.b, 1.0f}}}};
        VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                        .imageView = target.depth_view,
                                        .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                        .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                        .storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                        .clearValue = {.depthStencil = {1.0f, 0}}};
        VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                                  .renderArea = {{0, 0}, target.extent},
                                  .layerCount = 1,
                                  .colorAttachmentCount = 1,
                                  .pColorAttachments = &color,
                                  .pDepthAttachment = &depth};
        vkCmdBeginRendering(cmd, &rendering);
        frame.viewport({{0, 0}, target.extent});
        sample_.draw(frame);
        vkCmdEndRendering(cmd);

        VkImageLayout layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
        VkAccessFlags2 access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
        if (readback) {
            barrier(cmd, {.image = target.color,
                          .src_stage = stage,
                          .src_access = access,
                          .dst_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                          .dst_access = VK_ACCESS_2_TRANSFER_READ_BIT,
                          .old_layout = layout,
                          .new_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL});
            VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                     .imageExtent = {target.extent.width, target.extent.height, 1}};
            vkCmdCopyImageToBuffer(cmd, target.color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   *readback, 1, &region);
            // Makes the copy visible to the host once the frame's fence has signalled.
            VkBufferMemoryBarrier2 to_host{.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2,
                                           .srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT,
                                           .srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                           .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                                           .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT,
                                           .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                           .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                           .buffer = *readback,
                                           .size = VK_WHOLE_SIZE};
            VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                                 .bufferMemoryBarrierCount = 1,
                                 .pBufferMemoryBarriers = &to_host};
            vkCmdPipelineBarrier2(cmd, &dep);
            layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
            stage = VK_PIPELINE_STAGE_2_COPY_BIT;
            access = VK_ACCESS_2_NONE;
        }
        if (present)
            // Presentation is ordered by the render-done semaphore, so no destination stage.
            barrier(cmd, {.image = target.color,
                          .src_stage = stage,
                          .src_access = access,
                          .dst_stage = VK_PIPELINE_STAGE_2_NONE,
                          .dst_access = VK_ACCESS_2_NONE,
                          .old_layout = layout,
                          .new_layout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR});
        check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
        // Host writes before vkQueueSubmit are visible to the frame: no flush or barrier needed.
        renderer_.scene_sets().update(LIT_BINDING_SCENE, index, scene_);
    }

    void submit(FrameSlot& slot, VkSemaphore wait, VkSemaphore signal) {
        VkFence fence = slot.done;
        check(vkResetFences(ctx_.device(), 1, &fence), "vkResetFences");
        VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
        VkSubmitInfo submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
                            .waitSemaphoreCount = wait ? 1u : 0u,
                            .pWaitSemaphores = &wait,
                            .pWaitDstStageMask = &wait_stage,
                            .commandBufferCount = 1,
                            .pCommandBuffers = &slot.cmd,
                            .signalSemaphoreCount = signal ? 1u : 0u,
                            .pSignalSemaphores = &signal};
        check(vkQueueSubmit(ctx_.queue(), 1, &submit, fence), "vkQueueSubmit");
        ++number_;
    }

    uint64_t frames() const { return number_; }

private:
    const Context& ctx_;
    Renderer& renderer_;
    Sample& sample_;
    std::optional<float> fixed_time_;
    UniqueCommandPool pool_;
    FrameSlot slots_[kFramesInFlight];
    gpu::Scene scene_{};
    uint64_t number_ = 0;
    std::chrono::steady_clock::time_point start_;
};

// Tightly packed RGBA8, whatever the target's channel order.
std::vector<uint8_t> read_pixels(const Buffer& buffer, VkExtent2D extent, VkFormat format) {
    std::vector<uint8_t> rgba(size_t(extent.width) * extent.height * 4);
    std::memcpy(rgba.data(), buffer.mapped, rgba.size());
    const bool bgra = format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB;
    for (size_t i = 0; i < rgba.size(); i += 4) {
        if (bgra)
            std::swap(rgba[i], rgba[i + 2]);
        rgba[i + 3] = 255; // the frame as shown: opaque
    }
    return rgba;
}

void save(const fs::path& path, const Buffer& buffer, VkExtent2D extent, VkFormat format) {
    write_image(path, extent.width, extent.height, read_pixels(buffer, extent, format));
    std::printf("wrote %s (%ux%u)\n", fs::absolute(path).lexically_normal().c_str(), extent.width,
                extent.height);
}

Image make_depth(const Context& ctx, VkExtent2D extent) {
    return make_image(ctx, {.extent = extent,
                            .format = kDepthFormat,
                            .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                            .aspect = VK_IMAGE_ASPECT_DEPTH_BIT});
}

// ---------------------------------------------------------------------------------------------
// The two ways to run

// Resident memory and live Vulkan objects, after warm-up and at the end: what a soak test
// watches for growth.
struct Usage {
    int64_t rss_kib = 0, objects = 0;
    static Usage now() {
        long pages = 0, resident = 0;
        if (FILE* f = std::fopen("/proc/self/statm", "r")) {
            if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
                resident = 0;
            std::fclose(f);
        }
        return {resident * (sysconf(_SC_PAGESIZE) / 1024), g_live_objects.load()};
    }
};

void print_stats(uint64_t frames, const Usage& warm, const Usage& end) {
    std::printf("stats: frames %llu, rss_kib %lld -> %lld, vulkan_objects %lld -> %lld\n",
                static_cast<unsigned long long>(frames), static_cast<long long>(warm.rss_kib),
                static_cast<long long>(end.rss_kib), static_cast<long long>(warm.objects),
                static_cast<long long>(end.objects));
}

struct Instance {
    std::unique_ptr<Sample> sample;
    Params params; // points into *sample
};

Instance instantiate(SampleFactory make, const Options& o) {
    Instance out{make(), {}};
    out.sample->declare(out.params);
    for (const std::string& assignment : o.sets)
        out.params.set(assignment);
    for (const auto& [flag, value] : o.sample_options)
        *out.params.find_option(flag)->value = value;
    return out;
}

void run_headless(const Options& o, const SampleInfo& info, SampleFactory make) {
    const fs::path output = o.output.value_or(fs::path(std::string(info.id) + ".png"));
    check_writable(output);

    Context ctx({.validation = o.validation});
    const VkFormat color_format = VK_FORMAT_R8G8B8A8_UNORM;
    Renderer renderer(ctx, {color_format, kDepthFormat});
    Instance instance = instantiate(make, o);
    Sample* sample = instance.sample.get();
    sample->setup(renderer);

    Image color = make_image(
        ctx, {.extent = o.size,
              .format = color_format,
              .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    Image depth = make_depth(ctx, o.size);
    Buffer readback = make_host_buffer(ctx, VkDeviceSize(o.size.width) * o.size.height * 4,
                                       VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    const Target target{color, color.view, depth, depth.view, o.size};

    Loop loop(ctx, renderer, *sample, o.time.value_or(0.0f));
    const uint64_t frames = o.frames.value_or(1);
    Usage warm = Usage::now();
    while (loop.frames() < frames && !g_stop) {
        if (loop.frames() == frames / 10)
            warm = Usage::now();
        FrameSlot& slot = loop.begin_slot();
        const bool last = loop.frames() + 1 == frames;
        loop.record(slot, target, last ? &readback : nullptr, false);
        loop.submit(slot, VK_NULL_HANDLE, VK_NULL_HANDLE);
    }
    check(vkDeviceWaitIdle(ctx.device()), "vkDeviceWaitIdle");
    if (loop.frames() == frames) {
        save(output, readback, o.size, color_format);
        sample->finish(ctx);
    }
    if (o.stats)
        print_stats(loop.frames(), warm, Usage::now());
}

struct WindowInput {
    OrbitCamera* camera;
    OrbitCamera initial;
    const std::vector<KeyBinding>* keys;
    double last_x = 0, last_y = 0;
    bool rotating = false, panning = false;
};

void install_input(GLFWwindow* window, WindowInput& input) {
    glfwSetWindowUserPointer(window, &input);
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
        auto& in = *static_cast<WindowInput*>(glfwGetWindowUserPointer(w));
        const bool down = action == GLFW_PRESS;
        const bool pan = button == GLFW_MOUSE_BUTTON_RIGHT ||
                         (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_SHIFT));
        if (pan)
            in.panning = down;
        else if (button == GLFW_MOUSE_BUTTON_LEFT)
            in.rotating = down;
        if (!down)
            in.rotating = in.panning = false;
        glfwGetCursorPos(w, &in.last_x, &in.last_y);
    });
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
        auto& in = *static_cast<WindowInput*>(glfwGetWindowUserPointer(w));
        const float dx = float(x - in.last_x), dy = float(y - in.last_y);
        in.last_x = x;
        in.last_y = y;
        if (in.rotating)
            in.camera->orbit(-dx * 0.01f, dy * 0.01f);
        else if (in.panning)
            in.camera->pan(-dx * 0.002f, dy * 0.002f);
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
        auto& in = *static_cast<WindowInput*>(glfwGetWindowUserPointer(w));
        in.camera->zoom(std::pow(0.9f, float(dy)));
    });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
        auto& in = *static_cast<WindowInput*>(glfwGetWindowUserPointer(w));
        if (action == GLFW_RELEASE)
            return;
        for (const KeyBinding& binding : *in.keys)
            if (binding.key == key) {
                binding.action();
                return;
            }
        if (action != GLFW_PRESS)
            return;
        if (key == GLFW_KEY_ESCAPE)
            glfwSetWindowShouldClose(w, GLFW_TRUE);
        else if (key == GLFW_KEY_R)
            *in.camera = in.initial;
    });
}

void run_windowed(const Options& o, const SampleInfo& info, SampleFactory make) {
    if (o.output)
        check_writable(*o.output);
    const std::string title = std::string(info.id).substr(0, 2) + " " + info.title;
    Window window(title, o.size);
    ContextOptions context_options{.validation = o.validation,
                                   .instance_extensions = Window::instance_extensions(),
                                   .need_swapchain = true};
    Context ctx(context_options);
    Surface surface(ctx, window);
    Swapchain swapchain(ctx, surface, VK_PRESENT_MODE_FIFO_KHR);
    Renderer renderer(ctx, {swapchain.format(), kDepthFormat});
    Instance instance = instantiate(make, o);
    Sample* sample = instance.sample.get();
    sample->setup(renderer);

    WindowInput input{&sample->camera, sample->camera, &instance.params.key_bindings()};
    install_input(window.handle(), input);
    std::printf("%s%s", kWindowKeys, instance.params.describe_keys().c_str());

    Image depth;
    Buffer readback;
    auto rebuild = [&]() {
        check(vkDeviceWaitIdle(ctx.device()), "vkDeviceWaitIdle");
        if (!swapchain.resize(window.framebuffer_size()))
            return false;
        depth = make_depth(ctx, swapchain.extent());
        if (o.output && swapchain.can_read_back())
            readback = make_host_buffer(
                ctx, VkDeviceSize(swapchain.extent().width) * swapchain.extent().height * 4,
                VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        return true;
    };
    bool ready = rebuild();

    Loop loop(ctx, renderer, *sample, o.time);
    auto last_title = std::chrono::steady_clock::now();
    uint64_t title_frames = 0;
    bool saved = false;
    while (!window.should_close() && !g_stop && (!o.frames || loop.frames() < *o.frames)) {
        glfwPollEvents();
        if (!ready) {
            glfwWaitEventsTimeout(0.1); // minimised: nothing to draw into until restored
            ready = rebuild();
            continue;
        }
        FrameSlot& slot = loop.begin_slot();
        uint32_t image = 0;
        VkResult acquired = vkAcquireNextImageKHR(ctx.device(), swapchain.handle(), UINT64_MAX,
                                                  slot.acquired, VK_NULL_HANDLE, &image);
        if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
            ready = rebuild();
            continue;
        }
        if (acquired != VK_SUBOPTIMAL_KHR)
            check(acquired, "vkAcquireNextImageKHR");

        const bool last = o.frames && loop.frames() + 1 == *o.frames;
        const bool capture = last && o.output && readback.mapped;
        const Target target{swapchain.image(image), swapchain.view(image), depth, depth.view,
                            swapchain.extent()};
        loop.record(slot, target, capture ? &readback : nullptr, true);
        loop.submit(slot, slot.acquired, swapchain.render_done(image));

        VkSemaphore wait = swapchain.render_done(image);
        VkSwapchainKHR handle = swapchain.handle();
        VkPresentInfoKHR present{.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
                                 .waitSemaphoreCount = 1,
                                 .pWaitSemaphores = &wait,
                                 .swapchainCount = 1,
                                 .pSwapchains = &handle,
                                 .pImageIndices = &image};
        VkResult presented = vkQueuePresentKHR(ctx.queue(), &present);
        if (capture) {
            check(vkDeviceWaitIdle(ctx.device()), "vkDeviceWaitIdle");
            save(*o.output, readback, swapchain.extent(), swapchain.format());
            saved = true;
        }
        const VkExtent2D size = window.framebuffer_size();
        if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR ||
            size.width != swapchain.extent().width || size.height != swapchain.extent().height)
            ready = rebuild();
        else
            check(presented, "vkQueuePresentKHR");

        ++title_frames;
        const auto now = std::chrono::steady_clock::now();
        const double elapsed = std::chrono::duration<double>(now - last_title).count();
        if (elapsed > 0.5) {
            char text[64];
            std::snprintf(text, sizeof text, " - %.1f ms", 1000.0 * elapsed / title_frames);
            window.set_title(title + text);
            last_title = now;
            title_frames = 0;
        }
    }
    check(vkDeviceWaitIdle(ctx.device()), "vkDeviceWaitIdle");
    if (loop.frames() > 0)
        sample->finish(ctx);
    if (o.output && !saved && o.frames && loop.frames() == *o.frames)
        throw Error("cannot write " + o.output->string() +
                    ": this window's swapchain images cannot be read back");
}

} // namespace

int run(int argc, char** argv, const SampleInfo& info, SampleFactory make) {
    Params params;
    std::unique_ptr<Sample> probe = make();
    probe->declare(params);
    Options options;
    try {
        options = parse(argc, argv, params, probe->size);
    } catch (const UsageError& e) {
        std::fprintf(stderr, "%s: %s\nUsage: %s [options]\n%s", info.id, e.what(), info.id, kUsage);
        return 2;
    }
    if (options.help) {
        std::printf("%s - %s\nFrom the lecture slide: %s\n\nUsage: %s [options]\n%s\n%s%s\n%s",
                    info.id, info.title, info.slide, info.id,
                    (kUsage + std::string("\n") + params.describe_options()).c_str(), kWindowKeys,
                    params.describe_keys().c_str(), params.describe().c_str());
        return 0;
    }

    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    try {
        if (options.headless || !has_display())
            run_headless(options, info, make);
        else
            run_windowed(options, info, make);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", info.id, e.what());
        return 1;
    }
    if (int messages = Context::validation_messages()) {
        std::fprintf(stderr, "%s: %d validation message%s\n", info.id, messages,
                     messages == 1 ? "" : "s");
        return 3;
    }
    return 0;
}

} // namespace lit
