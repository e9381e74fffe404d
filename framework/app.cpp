#include "app.hpp"

#include "image_io.hpp"
#include "overlay.hpp"
#include "script.hpp"
#include "window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <malloc.h>
#include <new>
#include <optional>
#include <unistd.h>
#include <utility>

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
    view = {x1 - x0, extent.height};
    return {{int32_t(x0), 0}, view};
}

void Frame::viewport(VkRect2D area) const {
    // A window can be narrower than it has panels: an empty area gets an empty scissor, so its
    // draws draw nothing, and a viewport of one pixel, as a viewport cannot be empty.
    VkViewport vp{.x = float(area.offset.x),
                  .y = float(area.offset.y + int32_t(std::max(area.extent.height, 1u))),
                  .width = float(std::max(area.extent.width, 1u)),
                  .height = -float(std::max(area.extent.height, 1u)),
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

void Frame::bind(const Pipeline& pipeline, const DescriptorSets& sets) const {
    bind(pipeline);
    bind_sample_set(pipeline, sets);
}

void Frame::bind_sample_set(const Pipeline& pipeline, const DescriptorSets& sets) const {
    VkDescriptorSet set = sets.set(slot);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.layout, LIT_SET_SAMPLE,
                            1, &set, 0, nullptr);
}

void Frame::push(const Pipeline& pipeline, const glm::mat4& model, float viewport_aspect) const {
    gpu::Draw draw{camera.projection(viewport_aspect) * camera.view() * model, model};
    vkCmdPushConstants(cmd, pipeline.layout,
                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(draw),
                       &draw);
}

namespace {

// The length of the well-formed UTF-8 sequence at the start of `text` (1 to 4), or 0.
size_t utf8_length(std::string_view text) {
    const auto byte = [&](size_t i) { return static_cast<unsigned char>(text[i]); };
    const unsigned char lead = byte(0);
    const size_t n = lead < 0x80                    ? 1
                     : lead >= 0xC2 && lead <= 0xDF ? 2
                     : lead >= 0xE0 && lead <= 0xEF ? 3
                     : lead >= 0xF0 && lead <= 0xF4 ? 4
                                                    : 0;
    if (n == 0 || n > text.size())
        return 0;
    for (size_t i = 1; i < n; ++i)
        if ((byte(i) & 0xC0) != 0x80)
            return 0;
    // Overlong forms, surrogates and code points past U+10FFFF.
    if ((lead == 0xE0 && byte(1) < 0xA0) || (lead == 0xED && byte(1) > 0x9F) ||
        (lead == 0xF0 && byte(1) < 0x90) || (lead == 0xF4 && byte(1) > 0x8F))
        return 0;
    return n;
}

} // namespace

std::string one_line(std::string_view text) {
    std::string out;
    for (size_t i = 0; i < text.size();) {
        const char c = text[i];
        const size_t n = utf8_length(text.substr(i));
        if (c == '\n')
            out += "\\n";
        else if (c == '\r')
            out += "\\r";
        else if (c == '\t')
            out += "\\t";
        else if (n == 0 || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
            // A control character, or a byte that is no UTF-8 (a terminal would show it as it
            // pleases): its value.
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\x%02x",
                          unsigned(static_cast<unsigned char>(c)));
            out += escaped;
        } else {
            out.append(text.substr(i, n));
            i += n;
            continue;
        }
        ++i;
    }
    return out;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Command line

struct Options {
    bool help = false;
    bool headless = false;
    bool validation = false;
    bool best_practices = false;
    bool stats = false;
    std::optional<fs::path> output;
    VkExtent2D size{}; // the sample's own unless --size
    std::optional<uint64_t> frames;
    std::optional<float> time;
    std::vector<std::string> sets; // already validated against the sample's parameters
    std::vector<std::pair<std::string, std::string>> sample_options; // (flag, value)
    VkPresentModeKHR present_mode = VK_PRESENT_MODE_FIFO_KHR;
    bool no_ui = false;
    std::optional<uint64_t> screenshot_at;
    std::vector<ScriptStep> script;
    bool benchmark = false;
    std::optional<double> duration; // seconds measured by --benchmark
    bool batch = false;
};

constexpr uint32_t kMaxSide = 16384;
constexpr double kDefaultDuration = 5.0; // seconds --benchmark measures

const char* kUsage = R"(Options:
  --headless          render offscreen, without a window (the default when there is no display)
  --output PATH       write a frame to PATH (PNG, or any format OpenImageIO writes): headless,
                      the last frame (default ./<sample>.png); in a window, frame N of
                      --frames N or --screenshot-at N, else the last frame before it closes
  --size WxH          frame size in pixels (default 800x600 or the sample's own; 1..16384)
  --frames N          render N frames (headless default 1, or N of --screenshot-at N); a
                      window closes by itself after N frames
  --time SECONDS      fixed animation time, so a frame is reproducible (headless default 0;
                      -86400..86400)
  --set NAME=VALUE    set a parameter (repeatable; see Parameters below); the window's
                      overlay shows it, and lists the --set options for what it changed
  --present-mode MODE how a window presents: fifo (the default, vsync; it draws only
                      when the frame may change), fifo-relaxed, mailbox or immediate
                      (frames back to back); fifo when the window cannot do MODE
  --no-ui             start the window with the parameter overlay hidden (H or F1 shows it)
  --screenshot-at N   save frame N (counted from 1) as shown: to --output when given, else
                      ./<sample>-<k>.png in a window (as F12 does) or ./<sample>.png headless,
                      which then renders N frames unless --frames says more
  --script STEPS      drive the window, for tests: steps separated by ';' from frames N,
                      size WxH, hide, show, key NAME, drag BUTTON X,Y X,Y, scroll N,
                      ui NAME=VALUE, ui-state, close (see README); without a closing
                      close the window stays open after the last step
  --validation        enable VK_LAYER_KHRONOS_validation with synchronization validation;
                      any message makes the sample exit with status 3
  --validation=best-practices
                      the same plus the layer's best-practices checks (not the vendor ones);
                      the samples trip some of them by choice (tests/best_practices_allowed.txt
                      says which and why), so expect status 3
  --stats             headless: after the last frame, print resident memory and the heap in
                      use after warm-up (a tenth of the frames) and the lowest of each further
                      tenth, sampled ten times in it with the device idle (with --benchmark:
                      after the first frame and at the end), and live Vulkan objects after
                      warm-up and at the end
  --benchmark         render frames back to back (frames in flight, nothing read back or
                      written) for --duration seconds after the first frame and half a second
                      of warm-up (at most the duration), headless or in a window, then print
                      one line:
                      benchmark: sample=ID size=WxH frames=N fps=F median_ms=M p95_ms=P
                      max_ms=X startup_ms=S first_frame_ms=J first_frame_at=T (frame times
                      median, 95th percentile and longest); startup_ms is from
                      process start (as the kernel records it, to 1/100 s) to the first
                      frame finished, first_frame_ms is that frame alone (where lavapipe
                      compiles shaders), first_frame_at when it finished (CLOCK_BOOTTIME,
                      seconds: a launcher's own clock measures start-up to the microsecond);
                      in a window, time hidden is not counted (it waits to be shown
                      again, saying so), and a resize starts over
  --duration SECONDS  how long --benchmark measures, in drawn frames (default 5; 0.1..3600)
  --batch             render headless frames on request, for tests and tools that render many
                      variants with one device: requests come on standard input, one option
                      or value per line, a blank line ending each; a request takes --output
                      PATH (needed), --size, --time, --set and --frames (N frames, the last
                      written), starting from the command line's values and camera; each is
                      answered on standard output by 'done PATH validation_messages=N' (N:
                      messages since the start) or 'error: REASON'; a Vulkan failure ends the
                      process (status 1)
  --help              show this help
Exit status: 0 success (also when the window is closed, Esc is pressed, or on SIGINT,
SIGTERM or SIGHUP), 1 runtime failure, 2 bad command line, 3 validation messages.
)";

const char* kCameraKeys = R"(  left drag           orbit the camera around the point it looks at
  right or shift drag pan
  scroll              zoom
  R                   reset the camera
)";
const char* kWindowKeys = R"(  H or F1             hide or show the parameter overlay
  F12                 save the frame as shown, overlay included, to ./<sample>-<k>.png
  Esc                 quit (with a colour picker open: close it)
)";

// The --help section on the window's own controls.
std::string window_controls(const Sample& sample) {
    return std::string("Window controls:\n") + (sample.moves_camera ? kCameraKeys : "") +
           kWindowKeys;
}

// A count (of frames): an integer, written in digits.
template <typename T>
T parse_number(const std::string& option, const std::string& text) {
    if (const std::optional<T> value = number<T>(text))
        return *value;
    if (out_of_range<T>(text))
        throw UsageError(option + " " + text + ": out of range");
    throw UsageError(option + " " + text + ": not a whole number, in digits");
}

// Seconds: a finite number, in the type the option keeps it in.
template <typename T>
T parse_seconds(const std::string& option, const std::string& text) {
    const std::optional<T> s = finite_number<T>(text);
    if (!s && out_of_range<T>(text))
        throw UsageError(option + " " + text + ": out of range");
    if (!s)
        throw UsageError(option + " " + text + ": not a valid number of seconds");
    return *s;
}

VkExtent2D parse_size(const std::string& text) {
    const auto x = text.find('x');
    const std::string width = text.substr(0, x);
    const std::string height = x == std::string::npos ? "" : text.substr(x + 1);
    const std::string range =
        "--size " + text + ": each side must be 1.." + std::to_string(kMaxSide);
    if (out_of_range<int64_t>(width) || out_of_range<int64_t>(height))
        throw UsageError(range);
    constexpr int64_t kNone = INT64_MIN; // no number
    const int64_t w = number<int64_t>(width).value_or(kNone);
    const int64_t h = x == std::string::npos ? kNone : number<int64_t>(height).value_or(kNone);
    if (w == kNone || h == kNone)
        throw UsageError("--size " + text + ": expected WxH, e.g. 800x600");
    if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide)
        throw UsageError(range);
    return {uint32_t(w), uint32_t(h)};
}

VkPresentModeKHR parse_present_mode(const std::string& text) {
    if (text == "fifo")
        return VK_PRESENT_MODE_FIFO_KHR;
    if (text == "fifo-relaxed")
        return VK_PRESENT_MODE_FIFO_RELAXED_KHR;
    if (text == "mailbox")
        return VK_PRESENT_MODE_MAILBOX_KHR;
    if (text == "immediate")
        return VK_PRESENT_MODE_IMMEDIATE_KHR;
    throw UsageError("--present-mode " + text +
                     ": expected fifo, fifo-relaxed, mailbox or immediate");
}

const char* present_mode_name(VkPresentModeKHR mode) {
    switch (mode) {
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR:
        return "fifo-relaxed";
    case VK_PRESENT_MODE_MAILBOX_KHR:
        return "mailbox";
    case VK_PRESENT_MODE_IMMEDIATE_KHR:
        return "immediate";
    default:
        return "fifo";
    }
}

// A sample's own output file (15's and 16's --output-normal-map), written as its run ends.
bool is_output_option(const std::string& flag) {
    return flag.starts_with("--output");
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
        } else if (arg == "--validation=best-practices") {
            o.validation = o.best_practices = true;
        } else if (arg == "--stats") {
            o.stats = true;
        } else if (arg == "--benchmark") {
            o.benchmark = true;
        } else if (arg == "--batch") {
            o.batch = true;
        } else if (arg == "--duration") {
            const std::string text = value();
            const double s = parse_seconds<double>(arg, text);
            if (s < 0.1 || s > 3600)
                throw UsageError("--duration " + text + ": must be 0.1..3600 seconds");
            o.duration = s;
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
            // A day either way: a float there still tells hundredths of a second apart, and the
            // samples' angles (time x rate) stay finite (far past it, 14's overflowed and its
            // frame was NaN).
            const std::string text = value();
            o.time = parse_seconds<float>(arg, text);
            if (std::abs(*o.time) > 86400)
                throw UsageError("--time " + text + ": must be -86400..86400 seconds");
        } else if (arg == "--set") {
            o.sets.push_back(value());
            params.set(o.sets.back());
        } else if (const SampleOption* option = params.find_option(arg)) {
            *option->value = value();
            if (option->value->empty()) // else the sample's default file, without a word
                throw UsageError(arg + " needs a " + option->metavar);
            // The last one given is the one in effect, as for the framework's options.
            std::erase_if(o.sample_options, [&](const auto& given) { return given.first == arg; });
            o.sample_options.emplace_back(arg, *option->value);
        } else if (arg == "--present-mode") {
            o.present_mode = parse_present_mode(value());
        } else if (arg == "--no-ui") {
            o.no_ui = true;
        } else if (arg == "--screenshot-at") {
            const std::string text = value();
            const auto n = parse_number<int64_t>(arg, text);
            if (n < 1)
                throw UsageError("--screenshot-at " + text + ": frames count from 1");
            o.screenshot_at = uint64_t(n);
        } else if (arg == "--script") {
            const std::string text = value();
            std::vector<ScriptStep> steps = parse_script(text);
            if (steps.empty())
                throw UsageError("--script '" + text + "': no steps");
            for (ScriptStep& step : steps) {
                // Checked against the parameters now, so a bad value fails before any window.
                if (step.kind == ScriptStep::Kind::Ui) {
                    try {
                        params.set(step.assignment);
                    } catch (const UsageError& e) {
                        throw UsageError("--script step '" + step.text + "': " + e.what());
                    }
                }
                o.script.push_back(std::move(step));
            }
        } else {
            throw UsageError("unknown option '" + arg + "'");
        }
    }
    if (o.duration && !o.benchmark)
        throw UsageError("--duration: only --benchmark takes a duration");
    // A benchmark measures rendering alone: what reads frames back or ends the run early would
    // be measured with it.
    if (o.benchmark) {
        if (o.output || o.frames || o.screenshot_at || !o.script.empty())
            throw UsageError("--benchmark renders for --duration without reading frames back: "
                             "it takes no --output, --frames, --screenshot-at or --script");
        for (const auto& [flag, value] : o.sample_options)
            if (is_output_option(flag))
                throw UsageError("--benchmark writes nothing: it takes no " + flag);
    }
    if (o.batch && (o.benchmark || o.output || o.frames || o.screenshot_at || !o.script.empty() ||
                    o.stats || o.no_ui || o.present_mode != VK_PRESENT_MODE_FIFO_KHR))
        throw UsageError("--batch renders what each request asks for, headless: it takes no "
                         "--benchmark, --output, --frames, --screenshot-at, --script, --stats, "
                         "--no-ui or --present-mode");
    if (o.screenshot_at && o.frames && *o.screenshot_at > *o.frames)
        throw UsageError("--screenshot-at " + std::to_string(*o.screenshot_at) +
                         ": after the last frame (--frames " + std::to_string(*o.frames) + ")");
    return o;
}

// No output of the run may be another of its files: a sample's own output (--output-normal-map)
// and the frame, `frame` when one is written, would overwrite each other, and either would
// destroy an input (--height-map, --model) of the same name. Compared as the files they name,
// through links and other spellings; paths that cannot be resolved are left to the writers.
void check_outputs_differ(const std::vector<std::pair<std::string, std::string>>& sample_options,
                          const std::optional<fs::path>& frame) {
    auto resolved = [](const fs::path& p) {
        std::error_code ec;
        try {
            const fs::path r = fs::weakly_canonical(fs::absolute(through_links(p), ec), ec);
            return ec ? fs::path() : r;
        } catch (const Error&) {
            return fs::path(); // links in a loop, which the writer names
        }
    };
    struct File {
        std::string named, role; // "--height-map h.png", "--height-map reads"
        bool output;
        fs::path path;
    };
    std::vector<File> files;
    if (frame)
        files.push_back({"the frame's file " + frame->string(), "the frame is written to", true,
                         resolved(*frame)});
    for (const auto& [flag, value] : sample_options) {
        const bool output = is_output_option(flag);
        files.push_back(
            {flag + " " + value, flag + (output ? " writes" : " reads"), output, resolved(value)});
    }
    for (size_t i = 0; i < files.size(); ++i)
        for (size_t j = i + 1; j < files.size(); ++j) {
            const File &a = files[i], &b = files[j];
            if ((a.output || b.output) && !a.path.empty() && a.path == b.path) {
                // An output is named first: the frame's file only beside an input.
                const File& subject = b.output ? b : a;
                throw UsageError(subject.named + " is the file " + (&subject == &a ? b : a).role);
            }
        }
}

// Where a headless run without --output writes its frame.
fs::path default_output(const SampleInfo& info) {
    return std::string(info.id) + ".png";
}

// A display this GLFW can open a window on: X11's, or Wayland's when GLFW was built for Wayland
// (Debian's libglfw3 is X11 only; libglfw3-wayland is the Wayland build of it).
bool has_display() {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return (x11 && *x11) ||
           (wayland && *wayland && std::strstr(glfwGetVersionString(), "Wayland") != nullptr);
}

// SIGINT, SIGTERM and SIGHUP (the terminal it was started from closed) end the frame loop, so
// the sample still exits through its destructors, with status 0. A second signal gets the default
// action: a stuck sample can still be stopped.
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int signal) {
    g_stop = true;
    std::signal(signal, SIG_DFL);
}

// Hands SIGINT, SIGTERM and SIGHUP to on_signal, except a signal the run was started with
// ignored, which stays ignored: SIGHUP under nohup, SIGINT in a script's background job (a
// Ctrl-C meant for the script's foreground). `restart`: a system call the signal interrupts carries
// on (SA_RESTART); otherwise it fails, which ends a wait for input too.
void catch_stop_signals(bool restart) {
    struct sigaction stop {};
    stop.sa_handler = on_signal;
    stop.sa_flags = restart ? SA_RESTART : 0;
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction was {};
        if (sigaction(signal, nullptr, &was) == 0 && was.sa_handler != SIG_IGN)
            sigaction(signal, &stop, nullptr);
    }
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

    // Also when a failure unwinds the frame loop: nothing it recorded may still be running when
    // its command buffers, or the images and buffers declared before it, are destroyed.
    ~Loop() { vkDeviceWaitIdle(ctx_.device()); }
    Loop(const Loop&) = delete;
    Loop& operator=(const Loop&) = delete;

    FrameSlot& begin_slot() {
        FrameSlot& slot = slots_[number_ % kFramesInFlight];
        VkFence fence = slot.done;
        check(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
        return slot;
    }

    // Waits until the frame last recorded in `slot` has finished on the GPU.
    void wait(FrameSlot& slot) {
        VkFence fence = slot.done;
        check(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
    }

    // Records one frame into `slot.cmd`. `overlay` draws over the sample's main pass (the
    // window's parameter panel); with `readback`, the finished colour image is copied into it;
    // `present` leaves the image ready for presentation. Returns the frame's view through the
    // camera (Frame::view).
    VkExtent2D record(FrameSlot& slot, const Target& target, const Buffer* readback, bool present,
                      const std::function<void(VkCommandBuffer)>& overlay = {}) {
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
        // Leaves the image as the main pass did: COLOR_ATTACHMENT_OPTIMAL, written at
        // COLOR_ATTACHMENT_OUTPUT, which is what the barriers below start from.
        if (overlay)
            overlay(cmd);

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
        return frame.view;
    }

    void submit(FrameSlot& slot, VkSemaphore wait, VkSemaphore signal) {
        VkFence fence = slot.done;
        check(vkResetFences(ctx_.device(), 1, &fence), "vkResetFences");
        VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
        VkSubmitInfo submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
                            .waitSemaphoreCount = wait ? 1u : 0u,
                            .pWaitSemaphores = wait ? &wait : nullptr,
                            .pWaitDstStageMask = &wait_stage,
                            .commandBufferCount = 1,
                            .pCommandBuffers = &slot.cmd,
                            .signalSemaphoreCount = signal ? 1u : 0u,
                            .pSignalSemaphores = signal ? &signal : nullptr};
        check(vkQueueSubmit(ctx_.queue(), 1, &submit, fence), "vkQueueSubmit");
        ++number_;
    }

    uint64_t frames() const { return number_; }
    void set_time(std::optional<float> fixed_time) { fixed_time_ = fixed_time; }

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
    say_written(path, extent.width, extent.height);
}

Image make_depth(const Context& ctx, VkExtent2D extent) {
    return make_image(ctx, {.extent = extent,
                            .format = kDepthFormat,
                            .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                            .aspect = VK_IMAGE_ASPECT_DEPTH_BIT});
}

// ---------------------------------------------------------------------------------------------
// The two ways to run

#if defined(__SANITIZE_ADDRESS__)
// The sanitizer runtime's own count (GCC ships no allocator_interface.h that declares it).
extern "C" size_t __sanitizer_get_current_allocated_bytes();
#endif

// Bytes the program holds from malloc (under AddressSanitizer, which replaces malloc, its count).
int64_t heap_bytes() {
#if defined(__SANITIZE_ADDRESS__)
    return static_cast<int64_t>(__sanitizer_get_current_allocated_bytes());
#else
    const struct mallinfo2 m = mallinfo2();
    return static_cast<int64_t>(m.uordblks + m.hblkhd);
#endif
}

// --stats: resident memory and the heap in use after warm-up and at their lowest in each further
// tenth of the run, and live Vulkan objects after warm-up and at the end. A soak test reads growth
// that goes on from tenth to tenth as a leak, and tells it from a step (in some runs lavapipe
// takes a new MiB of pages every ~4100 frames, once or twice, then holds). The heap sees what
// resident memory cannot: a leak first fills the megabytes malloc keeps free (see lit::run).
// Some of what rendering holds comes and goes even with the device idle (lavapipe keeps a block
// of 192 KiB one time and not the next): a tenth's figures are the lowest of the samples taken
// in it, the floor a leak raises.
class Stats {
public:
    Stats() { warm(); }
    void sample() {
        long pages = 0, resident = 0;
        if (FILE* f = std::fopen("/proc/self/statm", "r")) {
            if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
                resident = 0;
            std::fclose(f);
        }
        low_rss_kib_ = std::min(low_rss_kib_, int64_t(resident) * (sysconf(_SC_PAGESIZE) / 1024));
        low_heap_kib_ = std::min(low_heap_kib_, heap_bytes() / 1024);
    }
    // Ends a tenth: its figures are the lowest sampled since the last mark.
    void mark() {
        if (low_heap_kib_ == kNone)
            return;
        rss_kib_.push_back(std::exchange(low_rss_kib_, kNone));
        heap_kib_.push_back(std::exchange(low_heap_kib_, kNone));
    }
    // Starts over: what came before was warm-up.
    void warm() {
        rss_kib_.clear();
        heap_kib_.clear();
        objects_warm_ = g_live_objects.load();
        sample();
        mark();
    }
    // After a last sample().
    void print(uint64_t frames) {
        mark();
        const auto list = [](const std::vector<int64_t>& values) {
            std::string text;
            for (int64_t v : values)
                text += " " + std::to_string(v);
            return text;
        };
        std::printf("stats: frames %llu, rss_kib%s, heap_kib%s, vulkan_objects %lld -> %lld\n",
                    static_cast<unsigned long long>(frames), list(rss_kib_).c_str(),
                    list(heap_kib_).c_str(), static_cast<long long>(objects_warm_),
                    static_cast<long long>(g_live_objects.load()));
    }

private:
    static constexpr int64_t kNone = std::numeric_limits<int64_t>::max();
    int64_t low_rss_kib_ = kNone, low_heap_kib_ = kNone;
    std::vector<int64_t> rss_kib_, heap_kib_;
    int64_t objects_warm_ = 0;
};

// --benchmark: the first frame timed alone, half a second of warm-up, then the interval between
// consecutive frames for the duration. Each interval is measured after waiting for the frame
// that last used the slot, so with frames in flight it is the time the device takes per frame,
// not the (shorter) time to record one. The warm-up is no longer than the duration: a shorter
// run is one for its first frame or its summary line (start-up, tests), not its frame times.
// The duration is of counted intervals, so time a window spends hidden does not shorten it.
class Benchmark {
public:
    using Clock = std::chrono::steady_clock;
    explicit Benchmark(double duration)
        : duration_(duration), warm_up_(std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(std::min(0.5, duration)))) {}

    // The first frame has finished on the device; `began` is when its recording began.
    void first_frame(Clock::time_point began) {
        const auto now = Clock::now();
        first_ms_ = ms(now - began);
        timespec at{};
        const bool clock = clock_gettime(CLOCK_BOOTTIME, &at) == 0;
        first_frame_at_ = double(at.tv_sec) + double(at.tv_nsec) * 1e-9;
        startup_ms_ = clock ? ms_since_process_start(first_frame_at_) : -1;
        warm_until_ = now + warm_up_;
    }

    // The interval in progress is not one frame's: the window was hidden, or its swapchain
    // rebuilt, since the last frame began. It ends uncounted at the next frame.
    void pause() { paused_ = true; }

    // Frames are drawn at `size` from now on. At a size other than the measured frames', the
    // measurement starts over, warm-up and all, so every frame the summary counts is of the size
    // it names; true when frames at another size were dropped.
    bool resize(VkExtent2D size) {
        const bool changed =
            size_.width && (size.width != size_.width || size.height != size_.height);
        size_ = size;
        if (!changed)
            return false;
        const bool dropped = measuring_ && !intervals_.empty();
        intervals_.clear();
        measured_ms_ = 0;
        measuring_ = false;
        warm_until_ = Clock::now() + warm_up_;
        return dropped;
    }

    // A later frame may begin: false once the measured time is over.
    bool next() {
        const auto now = Clock::now();
        if (now < warm_until_)
            return true;
        if (!measuring_ || paused_) {
            measuring_ = true;
            paused_ = false;
            last_ = now;
            return true;
        }
        intervals_.push_back(ms(now - last_));
        measured_ms_ += intervals_.back();
        last_ = now;
        return measured_ms_ < duration_ * 1000.0;
    }

    void print(const SampleInfo& info) const {
        std::vector<double> sorted = intervals_;
        std::sort(sorted.begin(), sorted.end());
        double total = 0;
        for (double t : sorted)
            total += t;
        auto at = [&](double q) {
            return sorted.empty()
                       ? 0.0
                       : sorted[std::min(sorted.size() - 1, size_t(q * double(sorted.size())))];
        };
        std::printf("benchmark: sample=%s size=%ux%u frames=%zu fps=%.1f median_ms=%.3f "
                    "p95_ms=%.3f max_ms=%.3f startup_ms=%.1f first_frame_ms=%.1f "
                    "first_frame_at=%.6f\n",
                    info.id, size_.width, size_.height, sorted.size(),
                    total > 0 ? 1000.0 * double(sorted.size()) / total : 0.0, at(0.5), at(0.95),
                    at(1.0), startup_ms_, first_ms_, first_frame_at_);
        std::fflush(stdout);
    }

private:
    static double ms(Clock::duration d) {
        return std::chrono::duration<double, std::milli>(d).count();
    }

    // From the process's start as the kernel records it (field 22 of /proc/self/stat, in clock
    // ticks since boot), so the dynamic loader and static initialisers count too, to `now`
    // (CLOCK_BOOTTIME seconds); -1 when /proc cannot say.
    static double ms_since_process_start(double now) {
        std::FILE* f = std::fopen("/proc/self/stat", "r");
        if (!f)
            return -1;
        char text[1024] = {};
        const size_t n = std::fread(text, 1, sizeof text - 1, f);
        std::fclose(f);
        // The command name (field 2) is in parentheses and may itself hold spaces.
        const char* p = std::strrchr(text, ')');
        if (!p || n == 0)
            return -1;
        unsigned long long start = 0;
        int field = 2;
        for (const char* c = p + 1; *c && field < 22; ++c)
            if (*c == ' ' && ++field == 22)
                start = std::strtoull(c + 1, nullptr, 10);
        if (field != 22)
            return -1;
        return (now - double(start) / double(sysconf(_SC_CLK_TCK))) * 1000.0;
    }

    double duration_;
    Clock::duration warm_up_;
    double first_ms_ = 0, startup_ms_ = 0, first_frame_at_ = 0;
    Clock::time_point warm_until_, last_;
    bool measuring_ = false, paused_ = false;
    VkExtent2D size_{};
    std::vector<double> intervals_;
    double measured_ms_ = 0; // the sum of intervals_
};

struct Instance {
    std::unique_ptr<Sample> sample;
    Params params; // points into *sample
};

// The sample's setup, and then its uploads: they run while setup goes on (Context::submit), so
// what setup made must outlive them, also when it throws and the sample is destroyed.
void set_up(Sample& sample, Renderer& renderer) {
    try {
        sample.setup(renderer);
    } catch (...) {
        vkDeviceWaitIdle(renderer.context().device());
        throw;
    }
    renderer.context().wait_submitted();
}

// A warning on stderr, one line: the run goes on.
void warn(const SampleInfo& info, const std::string& what) {
    std::fprintf(stderr, "%s: warning: %s\n", info.id, one_line(what).c_str());
}

// Each --set of a parameter this run ignores (Params::ignored_when).
void warn_ignored_sets(const SampleInfo& info, const Params& params,
                       const std::vector<std::string>& sets) {
    for (const std::string& warning : params.ignored_sets(sets))
        warn(info, warning);
}

Instance instantiate(SampleFactory make, const Options& o, const SampleInfo& info) {
    Instance out{make(), {}};
    out.sample->declare(out.params);
    for (const std::string& assignment : o.sets)
        out.params.set(assignment);
    for (const auto& [flag, value] : o.sample_options)
        *out.params.find_option(flag)->value = value;
    warn_ignored_sets(info, out.params, o.sets);
    return out;
}

// The headless frame's images, and the host buffer it is read back into.
struct Offscreen {
    static constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    Image color, depth;
    Buffer readback;
    VkExtent2D extent;

    Offscreen(const Context& ctx, VkExtent2D size)
        : color(make_image(ctx, {.extent = size,
                                 .format = kColorFormat,
                                 .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                          VK_IMAGE_USAGE_TRANSFER_SRC_BIT})),
          depth(make_depth(ctx, size)),
          readback(make_host_buffer(ctx, VkDeviceSize(size.width) * size.height * 4,
                                    VK_BUFFER_USAGE_TRANSFER_DST_BIT)),
          extent(size) {}

    Target target() const { return {color, color.view, depth, depth.view, extent}; }
};

// Renders `frames` frames back to back, frames in flight, and copies the `kept`-th of them
// (counted from 1) into the readback buffer; `each(i)` runs before the i-th frame (from 0).
// Returns, or throws, with the device idle: true once the kept frame is there, false when a
// signal ended the run first.
bool render_frames(const Context& ctx, Loop& loop, const Offscreen& offscreen, uint64_t frames,
                   uint64_t kept, const std::function<void(uint64_t)>& each = {}) {
    const Target target = offscreen.target();
    uint64_t i = 0;
    try {
        for (; i < frames && !g_stop; ++i) {
            if (each)
                each(i);
            FrameSlot& slot = loop.begin_slot();
            loop.record(slot, target, i + 1 == kept ? &offscreen.readback : nullptr, false);
            loop.submit(slot, VK_NULL_HANDLE, VK_NULL_HANDLE);
        }
    } catch (...) {
        // A batch goes on to its next request, which may replace `offscreen`.
        vkDeviceWaitIdle(ctx.device());
        throw;
    }
    check(vkDeviceWaitIdle(ctx.device()), "vkDeviceWaitIdle");
    return i >= kept;
}

constexpr const char* kRequestTakes =
    "a request takes --output PATH, and --size, --time, --set or --frames";

// A request line is never near this long (paths and values are short); a stream with no newline
// in it, a binary file say, is read through without keeping it all.
constexpr size_t kLongestLine = 1 << 20;

// One line of standard input, without its end (its first kLongestLine bytes and one more when it
// is longer), or nothing at its end or once a signal has asked the sample to stop (serve_batch
// lets the signal interrupt the read).
std::optional<std::string> read_line() {
    std::string line;
    int c;
    while ((c = std::getchar()) != EOF && c != '\n')
        if (line.size() <= kLongestLine)
            line += char(c);
    if (c == EOF && (line.empty() || g_stop))
        return std::nullopt;
    if (!line.empty() && line.back() == '\r') // a request file with Windows line ends
        line.pop_back();
    return line;
}

// --batch: each request is read like a command line, from the parameters and camera the process
// started with, so a frame does not depend on the requests before it.
void serve_batch(const Options& o, const SampleInfo& info, Context& ctx, Instance& instance,
                 Loop& loop) {
    say_written_on_stderr();
    catch_stop_signals(false); // a signal also ends the wait for the next request

    Sample& sample = *instance.sample;
    const OrbitCamera initial_camera = sample.camera; // as setup() left it
    std::vector<std::string> initial_values;
    for (const Param& p : instance.params.all())
        initial_values.push_back(p.name + "=" + Params::format(p));
    std::optional<Offscreen> offscreen;
    bool rendered = false;
    // A reason quotes what was wrong, which can be a line of any length: its start says enough.
    auto reply_error = [](const std::string& what) {
        const std::string reason = one_line(what);
        constexpr size_t kLongest = 400;
        size_t cut = std::min(reason.size(), kLongest);
        while (cut > 0 && cut < reason.size() && (reason[cut] & 0xC0) == 0x80)
            --cut; // not inside a UTF-8 sequence
        if (cut < reason.size())
            std::printf("error: %s... (%zu more bytes)\n", reason.substr(0, cut).c_str(),
                        reason.size() - cut);
        else
            std::printf("error: %s\n", reason.c_str());
        std::fflush(stdout);
    };

    // Until the requests end, or the replies cannot be written (their reader went away).
    for (bool more = true; more && !g_stop && !std::ferror(stdout);) {
        std::vector<std::string> args{info.id};
        while (true) {
            std::optional<std::string> line = read_line();
            if (!line && std::ferror(stdin) && !g_stop)
                throw Error(std::string("cannot read the requests from standard input: ") +
                            std::strerror(errno));
            if (!line || line->empty()) {
                more = line.has_value();
                break;
            }
            args.push_back(std::move(*line));
        }
        if (args.size() == 1)
            continue;
        if (g_stop) { // while the request was read: it is answered too, as a rendered one is
            reply_error("stopped by a signal before frame 1; nothing written");
            break;
        }
        if (std::any_of(args.begin(), args.end(),
                        [](const std::string& a) { return a.size() > kLongestLine; })) {
            reply_error("a request line is longer than " + std::to_string(kLongestLine >> 20) +
                        " MiB");
            continue;
        }

        Options request;
        try {
            // The arguments become C strings, which would end at the NUL.
            for (const std::string& a : args)
                if (a.find('\0') != std::string::npos)
                    throw UsageError("a request line holds a NUL byte");
            for (const std::string& assignment : initial_values)
                instance.params.set(assignment);
            sample.camera = initial_camera;
            // Checked first, as parsing one would already store its value, and the whole-run
            // modes would have parse() refuse the request's --output in their own words.
            for (const std::string& a : args) {
                if (instance.params.find_option(a))
                    throw UsageError(a + " is read once, at start-up: give it on the command line");
                if (a == "--batch" || a == "--benchmark")
                    throw UsageError(kRequestTakes);
            }
            std::vector<char*> argv;
            for (std::string& a : args)
                argv.push_back(a.data());
            request = parse(int(argv.size()), argv.data(), instance.params, o.size);
            if (!request.output || request.help || request.headless || request.validation ||
                request.stats || request.benchmark || request.batch || request.screenshot_at ||
                !request.script.empty() || !request.sample_options.empty() || request.no_ui ||
                request.present_mode != VK_PRESENT_MODE_FIFO_KHR)
                throw UsageError(kRequestTakes);
            check_writable(*request.output, request.size.width, request.size.height);
            check_outputs_differ(o.sample_options, request.output);
            warn_ignored_sets(info, instance.params, request.sets);
        } catch (const std::exception& e) {
            reply_error(e.what());
            continue;
        }

        if (!offscreen || offscreen->extent.width != request.size.width ||
            offscreen->extent.height != request.size.height) {
            check(vkDeviceWaitIdle(ctx.device()), "vkDeviceWaitIdle");
            offscreen.reset();
            offscreen.emplace(ctx, request.size);
        }
        loop.set_time(request.time ? request.time : o.time.value_or(0.0f));
        // As a headless run renders them; the last one is written.
        const uint64_t frames = request.frames.value_or(1);
        if (!render_frames(ctx, loop, *offscreen, frames, frames)) {
            // The request is answered still, as a headless run says it.
            reply_error("stopped by a signal before frame " + std::to_string(frames) +
                        "; nothing written");
            break;
        }
        rendered = true;
        try {
            write_image(*request.output, request.size.width, request.size.height,
                        read_pixels(offscreen->readback, request.size, Offscreen::kColorFormat));
        } catch (const Error& e) {
            reply_error(e.what());
            continue;
        }
        std::printf("done %s validation_messages=%d\n", request.output->c_str(),
                    Context::validation_messages());
        std::fflush(stdout);
    }
    check(vkDeviceWaitIdle(ctx.device()), "vkDeviceWaitIdle");
    if (rendered)
        sample.finish(ctx);
}

// `o.output` is where the frame goes (run() defaults it), unless the run is a batch or a
// benchmark.
void run_headless(const Options& o, const SampleInfo& info, SampleFactory make) {
    if (o.output)
        check_writable(*o.output, o.size.width, o.size.height);

    Context ctx({.validation = o.validation, .best_practices = o.best_practices});
    Renderer renderer(ctx, {Offscreen::kColorFormat, kDepthFormat});
    Instance instance = instantiate(make, o, info);
    Sample* sample = instance.sample.get();
    set_up(*sample, renderer);

    if (o.batch) {
        Loop loop(ctx, renderer, *sample, o.time.value_or(0.0f));
        return serve_batch(o, info, ctx, instance, loop);
    }
    const Offscreen offscreen(ctx, o.size); // before the loop, whose end waits for its frames
    Loop loop(ctx, renderer, *sample, o.time.value_or(0.0f));
    const Target target = offscreen.target();
    if (o.benchmark) {
        Benchmark bench(o.duration.value_or(kDefaultDuration));
        const auto began = Benchmark::Clock::now();
        FrameSlot& first = loop.begin_slot();
        loop.record(first, target, nullptr, false);
        loop.submit(first, VK_NULL_HANDLE, VK_NULL_HANDLE);
        loop.wait(first);
        bench.first_frame(began);
        bench.resize(o.size);
        Stats stats;
        while (!g_stop) {
            FrameSlot& slot = loop.begin_slot();
            if (!bench.next())
                break;
            loop.record(slot, target, nullptr, false);
            loop.submit(slot, VK_NULL_HANDLE, VK_NULL_HANDLE);
        }
        check(vkDeviceWaitIdle(ctx.device()), "vkDeviceWaitIdle");
        bench.print(info);
        if (o.stats) {
            stats.sample();
            stats.print(loop.frames());
        }
        return;
    }
    const uint64_t frames = o.frames.value_or(o.screenshot_at.value_or(1));
    const uint64_t kept = o.screenshot_at.value_or(frames); // the frame written
    Stats stats;
    // Sampled ten times a tenth, with the device idle, from the end of warm-up (the first tenth).
    uint64_t tenth = 1, hundredth = 10; // the next of each to sample at
    const bool sampled = render_frames(ctx, loop, offscreen, frames, kept, [&](uint64_t i) {
        if (!o.stats)
            return;
        bool due = false;
        for (; hundredth < 100 && i == frames * hundredth / 100; ++hundredth)
            due = true;
        if (!due)
            return;
        check(vkDeviceWaitIdle(ctx.device()), "vkDeviceWaitIdle");
        for (; tenth < 10 && i == frames * tenth / 10; ++tenth)
            tenth == 1 ? stats.warm() : stats.mark();
        stats.sample();
    });
    if (o.stats)
        stats.sample(); // before the frame is written, whose buffers stay
    if (sampled) {
        save(*o.output, offscreen.readback, o.size, Offscreen::kColorFormat);
        sample->finish(ctx);
    } else {
        // As a window closed early says it: the status stays 0, as for any signal.
        std::fprintf(stderr, "%s: stopped by a signal before frame %llu; nothing written\n",
                     info.id, static_cast<unsigned long long>(kept));
    }
    if (o.stats)
        stats.print(loop.frames());
}

// ---------------------------------------------------------------------------------------------
// The window

// Mouse and keys. Input the overlay's panel takes (a click on it, typing into a slider) does not
// also move the camera or trigger a key. The GLFW callbacks and --script's steps both come in
// through these members.
struct WindowInput {
    Window& window;
    Overlay& overlay;
    OrbitCamera& camera;
    const OrbitCamera initial;   // what R resets to
    const Params& params;        // the sample's, with its keys
    const bool moves_camera;     // Sample::moves_camera
    bool screenshot = false;     // F12: save the next frame
    uint64_t events = 0;         // GLFW's input and window events so far
    bool repeat_dropped = false; // a key repeat was ignored: so is the character after it
    double last_x = 0, last_y = 0;
    bool rotating = false, panning = false;
    int drag_button = -1;
    VkExtent2D view{}; // the latest frame's view through the camera (none yet: the window)

    // Left drag orbits; right drag, or shift + left drag, pans.
    void button(int which, bool down, int mods, double x, double y) {
        last_x = x;
        last_y = y;
        if (!moves_camera)
            return;
        if (!down) {
            if (which == drag_button) {
                rotating = panning = false;
                drag_button = -1;
            }
            return;
        }
        if (overlay.wants_mouse(x, y) || drag_button != -1)
            return;
        if (which == GLFW_MOUSE_BUTTON_RIGHT ||
            (which == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_SHIFT)))
            panning = true;
        else if (which == GLFW_MOUSE_BUTTON_LEFT)
            rotating = true;
        else
            return;
        drag_button = which;
    }

    void move(double x, double y) {
        const float dx = float(x - last_x), dy = float(y - last_y);
        last_x = x;
        last_y = y;
        if (rotating) {
            camera.orbit(-dx * 0.01f, dy * 0.01f);
        } else if (panning) {
            // The point at the target's depth follows the pointer: the view there is
            // 2 tan(fov / 2) distances high, spread over its height on the screen (the window's
            // size is in screen coordinates, as the pointer's are; a view's in pixels). A
            // column of side-by-side views is narrower than the window: its fov is its own.
            int width = 0, height = 0;
            glfwGetWindowSize(window.handle(), &width, &height);
            const VkExtent2D pixels = window.framebuffer_size();
            const VkExtent2D shown = view.width && view.height ? view : pixels;
            if (width <= 0 || height <= 0 || shown.width == 0 || shown.height == 0)
                return;
            const float fov = camera.vertical_fov(float(shown.width) / float(shown.height));
            const float on_screen =
                float(height) * float(shown.height) / float(std::max(pixels.height, 1u));
            const float per_pixel = 2.0f * std::tan(fov / 2) / on_screen;
            camera.pan(-dx * per_pixel, dy * per_pixel);
        }
    }

    // With the pointer at x, y.
    void scroll(double dy, double x, double y) {
        if (moves_camera && !overlay.wants_mouse(x, y))
            camera.zoom(std::pow(0.9f, float(dy)));
    }

    // A key acts once per press; held down, only a sample's moving keys act again (a toggle
    // that repeated would flicker and stop wherever the key was let go). With Ctrl, Alt or
    // Super held it is some other shortcut, none of the window's.
    void press(int key, bool repeat, int mods = 0) {
        if (overlay.wants_keyboard() || (mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER)))
            return;
        if (!repeat) {
            if (key == keys::Escape) {
                if (overlay.popup_open())
                    overlay.close_popups();
                else
                    window.request_close();
                return;
            }
            if (key == 'R' && moves_camera) {
                camera = initial;
                return;
            }
            if (key == 'H' || key == keys::F1)
                return overlay.toggle();
            if (key == keys::F12) {
                screenshot = true;
                return;
            }
        }
        if (const KeyBinding* binding = binding_for(key, repeat))
            params.press(*binding);
    }

    // The sample's binding `key` acts on, pressed or (held down) repeated; none is nullptr.
    const KeyBinding* binding_for(int key, bool repeat) const {
        for (const KeyBinding& binding : params.key_bindings())
            if (binding.key == key && (!repeat || binding.repeats))
                return &binding;
        return nullptr;
    }

    // Whether a repeat of `key`, held down, can change anything: a field open for typing takes
    // it, and a sample's moving key acts again; every other key acts once per press.
    bool acts_on_repeat(int key) const {
        return overlay.wants_keyboard() || binding_for(key, true) != nullptr;
    }
};

WindowInput& input_of(GLFWwindow* window) {
    return *static_cast<WindowInput*>(glfwGetWindowUserPointer(window));
}

// Each callback hands the event to the overlay first, then to the window's own input.
void install_input(GLFWwindow* window, WindowInput& input) {
    glfwSetWindowUserPointer(window, &input);
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
        ++input_of(w).events;
        Overlay::mouse_button(w, button, action, mods);
        double x = 0, y = 0;
        glfwGetCursorPos(w, &x, &y);
        input_of(w).button(button, action == GLFW_PRESS, mods, x, y);
    });
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
        ++input_of(w).events;
        input_of(w).move(x, y);
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double dx, double dy) {
        ++input_of(w).events;
        Overlay::scroll(w, dx, dy);
        double x = 0, y = 0;
        glfwGetCursorPos(w, &x, &y);
        input_of(w).scroll(dy, x, y);
    });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
        // A repeat nothing acts on is no event: a toggle held down draws nothing more.
        WindowInput& input = input_of(w);
        input.repeat_dropped = action == GLFW_REPEAT && !input.acts_on_repeat(key);
        if (input.repeat_dropped)
            return;
        ++input.events;
        Overlay::key(w, key, scancode, action, mods);
    });
    Overlay::listen_to_keys([](GLFWwindow* w, int key, bool repeat, int mods) {
        input_of(w).press(key, repeat, mods);
    });
    glfwSetCharCallback(window, [](GLFWwindow* w, unsigned int c) {
        if (std::exchange(input_of(w).repeat_dropped, false))
            return;
        ++input_of(w).events;
        Overlay::character(w, c);
    });
    glfwSetWindowFocusCallback(window, [](GLFWwindow* w, int focused) {
        ++input_of(w).events;
        Overlay::focus(w, focused);
    });
    glfwSetCursorEnterCallback(window, [](GLFWwindow* w, int entered) {
        ++input_of(w).events;
        Overlay::cursor_enter(w, entered);
    });
    // Uncovered, or resized: what was shown may be gone.
    glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) { ++input_of(w).events; });
    glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { ++input_of(w).events; });
}

// Milliseconds per frame, for the title and the overlay: the mean interval between consecutive
// frames drawn, over about half a second of them, or over fewer when drawing stops sooner.
class FrameTimer {
public:
    using Clock = std::chrono::steady_clock;
    // Counts a drawn frame; true when the mean has just been updated.
    bool frame() {
        const Clock::time_point now = Clock::now();
        if (drawing_) {
            sum_ += now - last_;
            ++intervals_;
        }
        drawing_ = true;
        last_ = now;
        return sum_ >= std::chrono::milliseconds(500) && update();
    }
    // Frames stop for a while (a window with nothing to draw, minimised or hidden): that time is
    // no frame's. True when the frames before made a new mean.
    bool pause() {
        drawing_ = false;
        return intervals_ > 0 && update();
    }
    float ms() const { return ms_; }

private:
    bool update() {
        ms_ = float(std::chrono::duration<double, std::milli>(sum_).count() / double(intervals_));
        sum_ = {};
        intervals_ = 0;
        return true;
    }
    bool drawing_ = false;
    Clock::time_point last_;
    Clock::duration sum_{};
    uint64_t intervals_ = 0;
    float ms_ = 0;
};

// One frame copied out of the swapchain, for --output, --screenshot-at and F12. There is one per
// frame in flight, so a copy stays readable until its slot records again, across a resize.
struct Capture {
    Buffer buffer;
    VkExtent2D extent{};
    uint64_t frame = 0; // the 1-based number of the frame it holds; 0 for none
};

// ./<sample>-<k>.png with the first k not taken, so no screenshot replaces an earlier one.
fs::path next_screenshot_path(const SampleInfo& info) {
    for (uint64_t k = 1;; ++k) {
        fs::path path = std::string(info.id) + "-" + std::to_string(k) + ".png";
        if (!fs::exists(path))
            return path;
    }
}

// What --script acts on: the window, its swapchain and the overlay.
struct WindowHost : ScriptHost {
    Window& window;
    Overlay& overlay;
    WindowInput& input;
    const Swapchain& swapchain;
    const bool& ready;
    const Loop& loop;
    uint64_t undrawable = 0;

    WindowHost(Window& w, Overlay& o, WindowInput& i, const Swapchain& s, const bool& r,
               const Loop& l)
        : window(w), overlay(o), input(i), swapchain(s), ready(r), loop(l) {}

    uint64_t frames_presented() const override { return loop.frames(); }
    bool drawable() const override { return window.drawable(); }
    uint64_t undrawable_turns() const override { return undrawable; }
    VkExtent2D swapchain_extent() const override {
        return ready ? swapchain.extent() : VkExtent2D{0, 0};
    }
    void resize(VkExtent2D size) override { window.set_size(size); }
    void hide() override { window.hide(); }
    void show() override { window.show(); }
    void press(int key) override { input.press(key, false); }
    void drag(int button, bool shift, double x0, double y0, double x1, double y1) override {
        const int glfw_button = button == 0 ? GLFW_MOUSE_BUTTON_LEFT : GLFW_MOUSE_BUTTON_RIGHT;
        const int mods = shift ? GLFW_MOD_SHIFT : 0;
        input.move(x0, y0);
        input.button(glfw_button, true, mods, x0, y0);
        input.move(x1, y1);
        input.button(glfw_button, false, mods, x1, y1);
    }
    // Where the script's last drag left the pointer.
    void scroll(double dy) override { input.scroll(dy, input.last_x, input.last_y); }
    bool ui_visible() const override { return overlay.visible(); }
    void ui_inject(const std::string& assignment) override { overlay.inject(assignment); }
    bool ui_injecting() const override { return overlay.injecting(); }
    std::string ui_state() const override { return overlay.state(); }
    void close() override { window.request_close(); }
};

void show_window(const Options& o, const SampleInfo& info, SampleFactory make, Window& window,
                 const std::string& title) {
    ContextOptions context_options{.validation = o.validation,
                                   .best_practices = o.best_practices,
                                   .instance_extensions = Window::instance_extensions(),
                                   .need_swapchain = true};
    Context ctx(context_options);
    Surface surface(ctx, window);
    Swapchain swapchain(ctx, surface, o.present_mode);
    if (swapchain.present_mode() != o.present_mode)
        std::printf("this window cannot present with %s; using fifo\n",
                    present_mode_name(o.present_mode));
    Renderer renderer(ctx, {swapchain.format(), kDepthFormat});
    Instance instance = instantiate(make, o, info);
    Sample& sample = *instance.sample;
    set_up(sample, renderer);

    Overlay overlay(
        ctx, window.handle(), swapchain.format(), instance.params,
        std::string(info.id).substr(0, 2) + " " + info.title,
        {.visible = !o.no_ui, .folded = sample.fold_panel, .camera = sample.moves_camera});
    WindowInput input{window,        overlay,         sample.camera,
                      sample.camera, instance.params, sample.moves_camera};
    install_input(window.handle(), input);
    std::printf("%s%s", window_controls(sample).c_str(), instance.params.describe_keys().c_str());
    std::fflush(stdout);

    Image depth;
    bool ready = false; // the swapchain, depth buffer and overlay targets match the window
    // Frames still to draw after the last event, for Dear ImGui to settle (a new window or popup
    // appears a frame after it is asked for, an auto-sized one takes another to size).
    constexpr int kSettleFrames = 4;
    int owed = kSettleFrames;
    bool said_too_large = false;
    bool said_hidden = false; // this hiding, during a benchmark
    auto rebuild = [&]() {
        check(vkDeviceWaitIdle(ctx.device()), "vkDeviceWaitIdle");
        const VkExtent2D size = window.framebuffer_size();
        const uint32_t largest = ctx.properties().limits.maxImageDimension2D;
        if (size.width > largest || size.height > largest) {
            // The window's size is in screen coordinates, its framebuffer's in pixels.
            int width = 0, height = 0;
            glfwGetWindowSize(window.handle(), &width, &height);
            const auto fit = [&](int side, uint32_t pixels) {
                return pixels > largest ? uint32_t(uint64_t(side) * largest / pixels)
                                        : uint32_t(side);
            };
            if (!std::exchange(said_too_large, true))
                std::fprintf(stderr,
                             "%s: warning: a window of %ux%u pixels is larger than this device's "
                             "largest image, %u pixels a side: made smaller\n",
                             info.id, size.width, size.height, largest);
            window.set_size({fit(width, size.width), fit(height, size.height)});
            return false;
        }
        if (!swapchain.resize(size))
            return false;
        depth = make_depth(ctx, swapchain.extent());
        std::vector<VkImageView> views;
        for (uint32_t i = 0; i < swapchain.image_count(); ++i)
            views.push_back(swapchain.view(i));
        overlay.set_targets(views, swapchain.extent());
        owed = kSettleFrames;
        return true;
    };

    // The frame --output or --screenshot-at names; --output alone keeps every frame's copy and
    // writes the last one when the window closes.
    const uint64_t wanted = o.screenshot_at.value_or(o.output ? o.frames.value_or(0) : 0);
    const bool keep_last = o.output && !wanted;
    bool wrote_wanted = false;
    Capture captures[kFramesInFlight];

    Loop loop(ctx, renderer, sample, o.time);
    WindowHost host(window, overlay, input, swapchain, ready, loop);
    Script script(o.script);
    FrameTimer timer;
    std::optional<Benchmark> bench;
    if (o.benchmark)
        bench.emplace(o.duration.value_or(kDefaultDuration));
    Benchmark::Clock::time_point first_began;
    uint64_t events_seen = 0;
    bool panel_needed = false;
    auto show_frame_time = [&] {
        char text[32];
        std::snprintf(text, sizeof text, " - %.1f ms", timer.ms());
        window.set_title(title + text);
    };
    while (!window.should_close() && !g_stop && (!o.frames || loop.frames() < *o.frames)) {
        glfwPollEvents();
        if (!script.done())
            owed = kSettleFrames; // for the frames after its last step too
        script.advance(host);
        if (window.should_close())
            break;
        // Not ready: the window was hidden (each undrawable turn below clears `ready`), resized,
        // or its swapchain went out of date. The time since the last frame, the rebuild's too, is
        // not a frame's.
        if (bench && !ready)
            bench->pause();
        // Minimised or hidden: nothing to draw into, or nothing anyone would see.
        if (!window.drawable() || (!ready && !(ready = rebuild()))) {
            // A benchmark waits for the window to come back, however long: a user watching it
            // hidden is told why it does not end.
            if (bench && !window.drawable() && !std::exchange(said_hidden, true))
                std::fprintf(stderr,
                             "%s: warning: the window is hidden: the benchmark waits until it "
                             "is shown again\n",
                             info.id);
            ready = false;
            ++host.undrawable;
            if (timer.pause())
                show_frame_time();
            glfwWaitEventsTimeout(0.05);
            continue;
        }
        // A vsynced window draws when its frame may change: on input or the window's events,
        // while the panel or a script needs frames, or the sample animates. Otherwise it waits,
        // costing nothing (for a tenth of a second at most: a signal does not end the wait).
        // Another present mode draws back to back, as a benchmark does, so its frame time is the
        // sample's.
        if (std::exchange(events_seen, input.events) != input.events)
            owed = kSettleFrames;
        // What the panel needed frames for settles too (a tooltip shown at last).
        const bool panel_needs = overlay.needs_frames();
        if (std::exchange(panel_needed, panel_needs) && !panel_needs)
            owed = kSettleFrames;
        const bool drawing = swapchain.present_mode() != VK_PRESENT_MODE_FIFO_KHR || bench ||
                             o.frames || (wanted && !wrote_wanted) ||
                             (sample.animated() && !o.time) || panel_needs || input.screenshot ||
                             owed > 0;
        if (!drawing) {
            // One frame more, for the panel to show the frame time the title does.
            if (timer.pause()) {
                show_frame_time();
                owed = 1;
                continue;
            }
            glfwWaitEventsTimeout(0.1);
            // A widget in use, held still, is drawn ten times a second, for its caret to blink.
            if (overlay.in_use())
                owed = 1;
            continue;
        }

        said_hidden = false;
        const uint32_t slot_index = uint32_t(loop.frames() % kFramesInFlight);
        if (loop.frames() == 0)
            first_began = Benchmark::Clock::now();
        FrameSlot& slot = loop.begin_slot();
        if (bench && bench->resize(swapchain.extent()))
            std::fprintf(stderr,
                         "%s: warning: the window was resized to %ux%u: the benchmark starts over "
                         "at that size\n",
                         info.id, swapchain.extent().width, swapchain.extent().height);
        if (bench && loop.frames() > 0 && !bench->next())
            break;
        uint32_t image = 0;
        const VkResult acquired = vkAcquireNextImageKHR(
            ctx.device(), swapchain.handle(), UINT64_MAX, slot.acquired, VK_NULL_HANDLE, &image);
        if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
            ready = false;
            continue;
        }
        if (acquired != VK_SUBOPTIMAL_KHR)
            check(acquired, "vkAcquireNextImageKHR");

        const Overlay::Requests requests = overlay.build(timer.ms());
        if (requests.reset_camera)
            sample.camera = input.initial;

        // Which copies this frame makes, and where they go.
        const uint64_t number = loop.frames() + 1;
        const bool to_wanted = number == wanted;
        const bool asked = input.screenshot || requests.screenshot; // F12, or the overlay's button
        const bool to_next = (to_wanted && !o.output) || asked;
        input.screenshot = false;
        const bool copy = swapchain.can_read_back() && (keep_last || to_wanted || to_next);
        Capture& capture = captures[slot_index];
        if (copy) {
            // This slot's previous frame has finished (begin_slot), so its copy can go.
            const VkExtent2D e = swapchain.extent();
            const VkDeviceSize bytes = VkDeviceSize(e.width) * e.height * 4;
            if (capture.buffer.size < bytes)
                capture.buffer = make_host_buffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
            capture.extent = e;
            capture.frame = number;
        }

        const Target target{swapchain.image(image), swapchain.view(image), depth, depth.view,
                            swapchain.extent()};
        input.view = loop.record(slot, target, copy ? &capture.buffer : nullptr, true,
                                 [&](VkCommandBuffer cmd) { overlay.record(cmd, image); });
        loop.submit(slot, slot.acquired, swapchain.render_done(image));

        VkSemaphore wait = swapchain.render_done(image);
        VkSwapchainKHR handle = swapchain.handle();
        VkPresentInfoKHR present{.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
                                 .waitSemaphoreCount = 1,
                                 .pWaitSemaphores = &wait,
                                 .swapchainCount = 1,
                                 .pSwapchains = &handle,
                                 .pImageIndices = &image};
        const VkResult presented = vkQueuePresentKHR(ctx.queue(), &present);
        if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR)
            ready = false;
        else
            check(presented, "vkQueuePresentKHR");
        const VkExtent2D size = window.framebuffer_size();
        if (size.width != swapchain.extent().width || size.height != swapchain.extent().height)
            ready = false;
        if (bench && loop.frames() == 1) {
            loop.wait(slot);
            bench->first_frame(first_began);
        }

        if (copy && (to_wanted || to_next)) {
            loop.wait(slot);
            if (to_wanted && o.output) {
                save(*o.output, capture.buffer, capture.extent, swapchain.format());
                wrote_wanted = true;
            }
            if (to_next) {
                try {
                    save(next_screenshot_path(info), capture.buffer, capture.extent,
                         swapchain.format());
                } catch (const Error& e) {
                    // A screenshot asked for from the window fails alone: the session goes on.
                    if (to_wanted && !o.output)
                        throw;
                    warn(info, e.what());
                }
                wrote_wanted = wrote_wanted || to_wanted;
            }
            std::fflush(stdout);
        } else if (to_next) {
            std::fprintf(stderr,
                         "%s: cannot save the frame: this window's images cannot be read "
                         "back\n",
                         info.id);
        }

        owed = std::max(owed - 1, 0);
        if (timer.frame())
            show_frame_time();
    }
    check(vkDeviceWaitIdle(ctx.device()), "vkDeviceWaitIdle");
    if (o.frames && loop.frames() >= *o.frames && !script.done()) {
        script.advance(host); // its last step may have finished with the last frame
        if (!script.done())
            std::fprintf(stderr, "%s: warning: --frames %llu ended the run at --script step '%s'\n",
                         info.id, static_cast<unsigned long long>(*o.frames),
                         script.current().c_str());
    }
    if (bench && loop.frames() > 0)
        bench->print(info);
    if (loop.frames() > 0)
        sample.finish(ctx);

    if (keep_last) {
        const Capture* last = nullptr;
        for (const Capture& c : captures)
            if (c.frame && c.frame == loop.frames())
                last = &c;
        if (last)
            save(*o.output, last->buffer, last->extent, swapchain.format());
        else if (loop.frames() > 0)
            throw Error("cannot write " + o.output->string() +
                        ": this window's images cannot be read back");
    } else if (wanted && !wrote_wanted) {
        if (loop.frames() >= wanted)
            throw Error("cannot save frame " + std::to_string(wanted) +
                        ": this window's images cannot be read back");
        std::fprintf(stderr, "%s: the window closed before frame %llu; no screenshot written\n",
                     info.id, static_cast<unsigned long long>(wanted));
    }
}

void run_windowed(const Options& o, const SampleInfo& info, SampleFactory make) {
    if (o.output)
        check_writable(*o.output, o.size.width, o.size.height);
    const std::string title = std::string(info.id) + " - " + info.title;
    Window window(info.id, title, o.size);
    try {
        show_window(o, info, make, window, title);
    } catch (const Error&) {
        // A window another client destroyed often fails a Vulkan call first (a lost surface),
        // before Xlib has seen the X server's error: the server's word names the problem.
        window.check_exists();
        throw;
    }
}

} // namespace

int run(int argc, char** argv, const SampleInfo& info, SampleFactory make) {
    // lavapipe allocates and frees its vertex and binning buffers every frame, on several
    // threads. glibc would give that memory back to the kernel (trimming a heap, unmapping a
    // block over the dynamic threshold) and fault it in again the next frame: up to tens of
    // thousands of page faults a second, each costly in a virtual machine. Kept for reuse, it
    // costs at most what one frame needs.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    guard_inputs();
    // First, so a signal at any point of the run ends it through its destructors.
    catch_stop_signals(true);
    // A reader of standard output that went away (a `| head`), or an X server's connection
    // that broke, makes a write fail instead of ending the process without a word: the run
    // says so at its end, as for a full disk, and a window's X error handler says the other.
    std::signal(SIGPIPE, SIG_IGN);
    Params params;
    std::unique_ptr<Sample> probe = make();
    try {
        probe->declare(params);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", info.id, one_line(e.what()).c_str());
        return 1;
    }
    Options options;
    bool headless = false;
    try {
        options = parse(argc, argv, params, probe->size);
        headless = options.headless || options.batch || !has_display();
        if (!options.help && headless) {
            // A window's options, which a headless run would ignore.
            if (!options.script.empty())
                throw UsageError("--script drives a window: it needs a display, and no --headless");
            if (options.present_mode != VK_PRESENT_MODE_FIFO_KHR || options.no_ui)
                throw UsageError(std::string(options.no_ui ? "--no-ui" : "--present-mode") +
                                 " is for a window: it needs a display, and no --headless");
        } else if (!options.help && options.stats) {
            throw UsageError("--stats is for a headless run: it needs --headless (or no display)");
        }
        if (headless && !options.batch && !options.benchmark && !options.output)
            options.output = default_output(info);
        check_outputs_differ(options.sample_options, options.output);
    } catch (const UsageError& e) {
        std::fprintf(stderr, "%s: %s (%s --help lists the options)\n", info.id,
                     one_line(e.what()).c_str(), info.id);
        return 2;
    }
    if (options.help) {
        std::printf("%s - %s\nFrom the lecture slide: %s\n\nUsage: %s [options]\n%s\n%s%s\n%s",
                    info.id, info.title, info.slide, info.id,
                    (kUsage + std::string("\n") + params.describe_options()).c_str(),
                    window_controls(*probe).c_str(), params.describe_keys().c_str(),
                    params.describe().c_str());
        if (std::fflush(stdout) != 0 || std::ferror(stdout)) { // a full disk, a closed pipe
            std::fprintf(stderr, "%s: error: cannot write the help: %s\n", info.id,
                         std::strerror(errno));
            return 1;
        }
        return 0;
    }

    try {
        if (headless)
            run_headless(options, info, make);
        else
            run_windowed(options, info, make);
    } catch (const std::bad_alloc&) { // its what() is "std::bad_alloc"
        std::fprintf(stderr, "%s: error: out of memory\n", info.id);
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", info.id, one_line(e.what()).c_str());
        return 1;
    }
    if (int messages = Context::validation_messages()) {
        std::fprintf(stderr, "%s: %d validation message%s\n", info.id, messages,
                     messages == 1 ? "" : "s");
        return 3;
    }
    // What the run printed (where a frame went, a benchmark's line, --batch's replies) must
    // have reached its reader: a full disk is a failed run, and so is a closed pipe.
    const bool flushed = std::fflush(stdout) == 0;
    if (!flushed || std::ferror(stdout)) {
        // errno is the flush's; an earlier write's was overwritten since.
        std::fprintf(stderr, "%s: error: cannot write to standard output%s%s\n", info.id,
                     flushed ? "" : ": ", flushed ? "" : std::strerror(errno));
        return 1;
    }
    return 0;
}

} // namespace lit
