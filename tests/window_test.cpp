// The window path, under Xvfb (one server for the test program): the presented frame, read back
// from the swapchain, equals the headless frame; the swapchain survives resizes, hiding and
// showing; the overlay shows the command line's parameters and its edits change the frame;
// screenshots; every way out of the window exits 0 without a validation message.
//
// In-window actions are driven by the sample's --script (frame counts and window state, no
// sleeps); the ways out come from outside the process, through tests/x_driver.sh.
#include "harness.hpp"
#include "raycast.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <gtest/gtest.h>
#include <optional>
#include <sstream>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace lit;
using namespace lit::test;
namespace fs = std::filesystem;

namespace {

// The asan preset preloads a library that keeps every module loaded, so LeakSanitizer can name
// the driver's leaks and tests/sanitizer/lsan.supp can suppress them. lavapipe's X11 presentation
// thread crashes at exit when its module stays loaded, so the samples started here run without
// the preload, and therefore without leak checking (the headless tests check the same code for
// leaks); AddressSanitizer and UndefinedBehaviorSanitizer still check every run.
const bool kSamplesRunWithoutThePreload = [] {
    const char* preload = std::getenv("LD_PRELOAD");
    if (preload == nullptr || std::string(preload).find("liblit_no_dlclose") == std::string::npos)
        return false;
    unsetenv("LD_PRELOAD");
    const char* asan = std::getenv("ASAN_OPTIONS");
    setenv("ASAN_OPTIONS", ((asan ? std::string(asan) + ":" : "") + "detect_leaks=0").c_str(), 1);
    return true;
}();

// One X server for every test of the program: starting one per run cost more than most runs.
// Each sample opens its own top-level window, and with no window manager nothing a test leaves
// on the server (there is nothing: every run waits for its sample to exit) reaches the next.
class XServer : public ::testing::Environment {
public:
    void SetUp() override {
        int fds[2];
        if (pipe(fds) != 0)
            return;
        const pid_t pid = fork();
        if (pid == 0) {
            // The server ends with the test program, however that ends.
            prctl(PR_SET_PDEATHSIG, SIGTERM);
            // -displayfd 3: the server picks a free display and writes its number there once it
            // accepts clients, so nothing has to wait and guess. -noreset: by default the server
            // resets, compiling its keymap again, each time its last client leaves, which here is
            // after every run.
            if (fds[0] != 3)
                close(fds[0]);
            if (fds[1] != 3) {
                dup2(fds[1], 3);
                close(fds[1]);
            }
            const int null = open("/dev/null", O_RDWR);
            for (int fd = 0; fd < 3; ++fd)
                dup2(null, fd);
            execlp("Xvfb", "Xvfb", "-displayfd", "3", "-screen", "0", "1024x768x24", "-noreset",
                   "-nolisten", "tcp", static_cast<char*>(nullptr));
            _exit(127);
        }
        close(fds[1]);
        if (pid < 0) {
            close(fds[0]);
            return;
        }
        pid_ = pid;
        FILE* from = fdopen(fds[0], "r");
        char line[64];
        if (from && std::fgets(line, sizeof line, from)) {
            display_ = ":" + std::to_string(std::atoi(line));
            setenv("DISPLAY", display_.c_str(), 1);
        }
        if (from)
            std::fclose(from);
        if (display_.empty()) // not installed (exec failed), or it did not start
            TearDown();
    }
    void TearDown() override {
        if (pid_ > 0) {
            kill(pid_, SIGTERM);
            waitpid(pid_, nullptr, 0);
            pid_ = -1;
        }
    }
    static bool running() { return !display_.empty(); }

private:
    pid_t pid_ = -1;
    static inline std::string display_;
};
const auto* const g_x_server = ::testing::AddGlobalTestEnvironment(new XServer);

bool have_xdotool() {
    return std::system("command -v xdotool >/dev/null 2>&1") == 0;
}

// Every sample in the registry, so a new sample is covered without touching this file.
std::vector<std::string> registry_samples() {
    std::ifstream in(LIT_REGISTRY_FILE);
    std::stringstream text;
    text << in.rdbuf();
    const std::string json = text.str();
    // registry.json as lit_write_registry() writes it: `"id" : "NN_name"` in each entry.
    std::vector<std::string> ids;
    for (size_t at = json.find("\"id\""); at != std::string::npos;
         at = json.find("\"id\"", at + 1)) {
        const size_t open = json.find('"', json.find(':', at)), close = json.find('"', open + 1);
        ids.push_back(json.substr(open + 1, close - open - 1));
    }
    return ids;
}

// Runs `id` in a window with validation on; `driver` is an x_driver.sh action.
RunResult run_window(const std::string& id, std::vector<std::string> args, const fs::path& cwd = {},
                     const std::string& driver = {}) {
    args.insert(args.begin(), "--validation");
    std::vector<std::string> wrapper;
    if (!driver.empty())
        wrapper = {"sh", LIT_TESTS_DIR "/x_driver.sh", driver};
    return run(id, args, {.unset = {"WAYLAND_DISPLAY"}, .cwd = cwd, .wrapper = wrapper});
}

void expect_clean_exit(const RunResult& r) {
    EXPECT_EQ(r.exit_code, 0) << r.command << "\n" << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
}

fs::path fresh_dir(const std::string& name) {
    fs::path dir = artifact_dir("window") / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Expects `file` to hold exactly the `headless` frame.
void expect_frame(const fs::path& file, const img::Image& headless) {
    ASSERT_TRUE(fs::exists(file)) << file;
    ASSERT_FALSE(headless.empty());
    const img::Image windowed = img::load(file);
    ASSERT_EQ(windowed.width, headless.width) << file;
    ASSERT_EQ(windowed.height, headless.height) << file;
    const img::DiffReport d = img::diff(windowed, headless, 1);
    EXPECT_EQ(d.over_tolerance, 0u) << file << ": " << d.describe();
}

// Expects `file` to hold exactly the headless frame rendered with `args` at `size`.
void expect_headless_frame(const fs::path& file, const std::string& id, const std::string& tag,
                           const std::vector<std::string>& args, const std::string& size) {
    expect_frame(file, render(id, tag, args, size));
}

// The overlay's "ui ..." lines from --script's ui-state step.
std::vector<std::string> ui_lines(const std::string& out) {
    std::vector<std::string> lines;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);)
        if (line.rfind("ui ", 0) == 0)
            lines.push_back(line);
    return lines;
}

// The panel's rectangle, from --script's ui-state line "ui window X Y W H" (the first one).
struct PanelRect {
    float x = 0, y = 0, w = 0, h = 0;
    // With one pixel of slack around the panel for its antialiased border.
    bool covers(int px, int py) const {
        return px >= x - 1 && px <= x + w + 1 && py >= y - 1 && py <= y + h + 1;
    }
};
std::optional<PanelRect> panel_rect(const std::string& out) {
    for (const std::string& line : ui_lines(out))
        if (PanelRect r;
            std::sscanf(line.c_str(), "ui window %f %f %f %f", &r.x, &r.y, &r.w, &r.h) == 4)
            return r;
    return std::nullopt;
}

bool has_line(const std::vector<std::string>& lines, const std::string& line) {
    return std::find(lines.begin(), lines.end(), line) != lines.end();
}

#define REQUIRE_XVFB()                                                                             \
    if (!XServer::running())                                                                       \
    GTEST_SKIP() << "no X server: Xvfb is not installed or did not start"
// For the tests that act on the window from outside (x_driver.sh) with xdotool.
#define REQUIRE_XVFB_AND_XDOTOOL()                                                                 \
    REQUIRE_XVFB();                                                                                \
    if (!have_xdotool())                                                                           \
    GTEST_SKIP() << "xdotool is not installed"

class Window : public ::testing::TestWithParam<std::string> {};

const std::string kSample = "01_unlit";

} // namespace

// With the overlay hidden, the window shows exactly the headless frame of the same size, time
// and parameters.
TEST_P(Window, PresentedFrameEqualsHeadlessFrame) {
    REQUIRE_XVFB();
    const std::string id = GetParam();
    const fs::path output = artifact_dir(id) / "window.png";
    fs::remove(output);
    const RunResult r = run_window(id, {"--no-ui", "--size", "192x96", "--time", "0.5", "--frames",
                                        "4", "--output", output.string()});
    expect_clean_exit(r);
    expect_headless_frame(output, id, "window-reference", {"--time", "0.5"}, "192x96");
}

INSTANTIATE_TEST_SUITE_P(Samples, Window, ::testing::ValuesIn(registry_samples()),
                         [](const auto& info) { return info.param; });

// Resized several times (down to 1x1 and up again), hidden and shown again while rendering,
// with the overlay shown until the last size; the last frame is correct at the final size.
// Sample 03 has three panels, so a size that splits badly shows at once.
TEST(WindowResize, ResizedHiddenAndShownItEndsWithACorrectFrameAtTheFinalSize) {
    REQUIRE_XVFB();
    const std::string id = "03_smooth_shading";
    const fs::path output = artifact_dir(id) / "window-resized.png";
    fs::remove(output);
    const RunResult r = run_window(
        id, {"--time", "0.5", "--size", "200x100", "--output", output.string(), "--script",
             "frames 2; size 320x160; frames 2; size 97x61; frames 2; hide; show; "
             "frames 2; size 1x1; frames 2; size 640x200; hide; show; frames 1; "
             "key H; size 240x120; frames 3; close"});
    expect_clean_exit(r);
    EXPECT_NE(r.out.find("(240x120)"), std::string::npos) << r.out;
    expect_headless_frame(output, id, "window-resized-reference", {"--time", "0.5"}, "240x120");
}

// --set values show in the overlay's widgets, each of the kind its parameter asks for (ui-state
// as the first step waits for the first frame, which builds the panel).
TEST(Overlay, ShowsTheParametersSetOnTheCommandLine) {
    REQUIRE_XVFB();
    const RunResult r = run_window(
        kSample, {"--set", "color=1,0,0.5", "--set", "spin=-2", "--script", "ui-state; close"});
    expect_clean_exit(r);
    const auto lines = ui_lines(r.out);
    EXPECT_TRUE(has_line(lines, "ui param color colour-picker 1,0,0.5")) << r.out;
    EXPECT_TRUE(has_line(lines, "ui param spin slider -2")) << r.out;
    EXPECT_TRUE(has_line(lines, "ui param background colour-picker 0.08,0.08,0.1")) << r.out;
}

// An edit through the overlay (the widget's path, injected by the script) changes the frame:
// hidden again with H, the window shows the headless frame of --set with the same value. Right
// after the edits, ui-state shows the edited values.
TEST(Overlay, AnEditThroughTheOverlayChangesTheFrame) {
    REQUIRE_XVFB();
    const fs::path output = artifact_dir(kSample) / "window-ui-edit.png";
    fs::remove(output);
    const RunResult r = run_window(
        kSample, {"--size", "160x120", "--time", "0.5", "--output", output.string(), "--script",
                  "frames 1; ui color=0,1,0; ui spin=1.25; ui-state; key H; "
                  "frames 2; close"});
    expect_clean_exit(r);
    const auto lines = ui_lines(r.out);
    EXPECT_TRUE(has_line(lines, "ui param color colour-picker 0,1,0")) << r.out;
    EXPECT_TRUE(has_line(lines, "ui param spin slider 1.25")) << r.out;
    // The overlay offers the command line for what was changed, and that command line renders
    // the same frame headless.
    const std::string offered = "ui set --set color=0,1,0 --set spin=1.25";
    ASSERT_TRUE(has_line(lines, offered)) << r.out;
    std::vector<std::string> args{"--time", "0.5"};
    std::istringstream words(offered.substr(std::string("ui set ").size()));
    for (std::string word; words >> word;)
        args.push_back(word);
    expect_headless_frame(output, kSample, "window-ui-edit-reference", args, "160x120");
    // And it is not the unedited frame.
    const img::Image before = render(kSample, "window-ui-unedited", {"--time", "0.5"}, "160x120");
    ASSERT_FALSE(before.empty());
    EXPECT_GT(img::diff(img::load(output), before, 1).over_tolerance, 100u);
}

// The panel is drawn over the frame only inside its own rectangle; outside it, the frame is
// the headless one.
TEST(Overlay, IsDrawnOnlyInsideItsPanel) {
    REQUIRE_XVFB();
    const fs::path output = artifact_dir(kSample) / "window-ui-shown.png";
    fs::remove(output);
    const RunResult r =
        run_window(kSample, {"--size", "480x360", "--time", "0.5", "--output", output.string(),
                             "--script", "frames 3; ui-state; close"});
    expect_clean_exit(r);
    const std::optional<PanelRect> rect = panel_rect(r.out);
    ASSERT_TRUE(rect) << r.out;
    ASSERT_GT(rect->w, 50);
    ASSERT_GT(rect->h, 50);
    const img::Image headless =
        render(kSample, "window-ui-shown-reference", {"--time", "0.5"}, "480x360");
    ASSERT_FALSE(headless.empty());
    const img::Image shown = img::load(output);
    const img::DiffReport outside =
        img::diff(shown, headless, 1, [&](int px, int py) { return !rect->covers(px, py); });
    EXPECT_EQ(outside.over_tolerance, 0u) << outside.describe();
    EXPECT_GT(outside.compared, size_t(shown.width * shown.height / 4)) << outside.describe();
    const img::DiffReport panel =
        img::diff(shown, headless, 1, [&](int px, int py) { return rect->covers(px, py); });
    EXPECT_GT(panel.over_tolerance, panel.compared / 4) << "the panel should cover its rectangle";
}

// A failure in the middle of the frame loop unwinds it cleanly: one line naming the problem,
// status 1, and no validation message about objects destroyed while in use.
TEST(Overlay, AnEditWhileItIsHiddenFailsCleanly) {
    REQUIRE_XVFB();
    const RunResult r = run_window(kSample, {"--no-ui", "--script", "frames 2; ui spin=1"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("the overlay is hidden"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

// A parameter the run ignores (13's segments with --model) is shown greyed out, and an edit
// of it changes nothing and says why.
TEST(Overlay, AParameterTheRunIgnoresIsNotEdited) {
    REQUIRE_XVFB();
    const fs::path model = fs::path(LIT_TESTS_DIR).parent_path() / "assets/meshes/cube.glb";
    const RunResult r =
        run_window("13_more_polygons", {"--size", "160x120", "--model", model.string(), "--script",
                                        "frames 1; ui segments=8; frames 1; ui-state; close"});
    expect_clean_exit(r);
    const auto lines = ui_lines(r.out);
    EXPECT_TRUE(has_line(lines, "ui error segments is ignored: --model draws the model in place "
                                "of the spheres"))
        << r.out;
    EXPECT_TRUE(has_line(lines, "ui param segments int-slider 0")) << r.out;
    EXPECT_EQ(r.out.find("segments=8"), std::string::npos) << "no edit reported: " << r.out;
}

// --no-ui starts with the panel hidden; F1 shows it, and H hides it again.
TEST(Overlay, NoUiStartsHiddenAndF1AndHToggleIt) {
    REQUIRE_XVFB();
    const RunResult r = run_window(kSample, {"--no-ui", "--script",
                                             "frames 1; ui-state; key F1; frames 1; ui-state; "
                                             "key H; frames 1; ui-state; close"});
    expect_clean_exit(r);
    const auto lines = ui_lines(r.out);
    std::vector<std::string> states;
    for (const std::string& line : lines)
        if (line == "ui hidden" || line.rfind("ui window ", 0) == 0)
            states.push_back(line == "ui hidden" ? "hidden" : "shown");
    EXPECT_EQ(states, (std::vector<std::string>{"hidden", "shown", "hidden"})) << r.out;
}

// F12 saves the next frame into the working directory, never over an earlier screenshot, and
// says where.
TEST(Screenshot, F12SavesThePresentedFrameInTheWorkingDirectory) {
    REQUIRE_XVFB();
    const fs::path dir = fresh_dir("f12");
    const RunResult r = run_window(kSample,
                                   {"--no-ui", "--size", "160x120", "--time", "0.5", "--script",
                                    "frames 2; key F12; frames 1; key F12; frames 1; close"},
                                   dir);
    expect_clean_exit(r);
    const img::Image headless =
        render(kSample, "window-f12-reference", {"--time", "0.5"}, "160x120");
    for (const char* name : {"01_unlit-1.png", "01_unlit-2.png"}) {
        EXPECT_NE(r.out.find("wrote " + (dir / name).string()), std::string::npos)
            << name << " not reported in:\n"
            << r.out;
        expect_frame(dir / name, headless);
    }
    EXPECT_FALSE(fs::exists(dir / "01_unlit-3.png"));
}

// F12 in a script waits for the frame it saves, so the steps after it are not in that frame, and
// the script can end right after it: here the diffuse term goes off between two screenshots.
TEST(Screenshot, F12InAScriptSavesTheFrameBeforeTheStepsAfterIt) {
    REQUIRE_XVFB();
    const std::string id = "06_diffuse";
    const fs::path dir = fresh_dir("f12-then-key");
    const RunResult r = run_window(id,
                                   {"--no-ui", "--size", "160x120", "--time", "0", "--script",
                                    "frames 1; key F12; key 2; key F12; close"},
                                   dir);
    expect_clean_exit(r);
    expect_headless_frame(dir / (id + "-1.png"), id, "f12-then-key-on", {"--time", "0"}, "160x120");
    expect_headless_frame(dir / (id + "-2.png"), id, "f12-then-key-off",
                          {"--time", "0", "--set", "diffuse_term=off"}, "160x120");
}

// A screenshot that cannot be written (here, in /proc) is a warning: the session goes on, and the
// message names the file asked for, not the temporary one it was written to.
TEST(Screenshot, F12ThatCannotBeWrittenIsAWarning) {
    REQUIRE_XVFB();
    const RunResult r = run_window(
        kSample, {"--no-ui", "--size", "64x48", "--script", "frames 1; key F12; frames 2; close"},
        "/proc");
    expect_clean_exit(r);
    EXPECT_NE(r.err.find("01_unlit: warning: cannot write 01_unlit-1.png: "), std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find(".partial"), std::string::npos) << r.err;
}

// --screenshot-at N writes frame N to --output, and with --frames the window closes by itself.
TEST(Screenshot, AtAFrameToTheOutputPathAndTheWindowClosesAfterFrames) {
    REQUIRE_XVFB();
    const fs::path dir = fresh_dir("screenshot-at");
    const fs::path output = dir / "frame3.png";
    const RunResult r =
        run_window(kSample, {"--no-ui", "--size", "160x120", "--time", "0.5", "--screenshot-at",
                             "3", "--frames", "5", "--output", output.string()});
    expect_clean_exit(r);
    EXPECT_NE(r.out.find("wrote " + output.string()), std::string::npos) << r.out;
    expect_headless_frame(output, kSample, "window-at-reference", {"--time", "0.5"}, "160x120");
    EXPECT_FALSE(fs::exists(dir / "01_unlit-1.png"));
}

// Without --output, --screenshot-at saves where F12 does.
TEST(Screenshot, AtAFrameWithoutOutputGoesToTheWorkingDirectory) {
    REQUIRE_XVFB();
    const fs::path dir = fresh_dir("screenshot-at-cwd");
    const RunResult r =
        run_window(kSample,
                   {"--no-ui", "--size", "160x120", "--time", "0.5", "--screenshot-at", "2",
                    "--frames", "3", "--script", "frames 1; frames 100"},
                   dir);
    expect_clean_exit(r);
    expect_headless_frame(dir / "01_unlit-1.png", kSample, "window-at-cwd-reference",
                          {"--time", "0.5"}, "160x120");
    EXPECT_EQ(
        run_window(kSample, {"--no-ui", "--size", "64x48", "--frames", "2", "--script", "frames 2"})
            .err.find("ended the run"),
        std::string::npos)
        << "the script's last step finished with the last frame";
    // --frames ended the run with the script unfinished: said, not an error.
    EXPECT_NE(r.err.find("warning: --frames 3 ended the run at --script step 'frames 100'"),
              std::string::npos)
        << r.err;
}

namespace {

struct Silhouette {
    double x = 0, y = 0; // centroid, pixels
    size_t pixels = 0;
};

// Where the object is: every pixel that differs from the top-left corner (the background), in
// the columns from x0 up to x1 (-1: the image's width).
Silhouette silhouette(const img::Image& image, int x0 = 0, int x1 = -1) {
    Silhouette s;
    const img::Rgba background = image.at(x0, 0);
    for (int y = 0; y < image.height; ++y)
        for (int x = x0; x < (x1 < 0 ? image.width : x1); ++x)
            if (image.at(x, y) != background) {
                s.x += x;
                s.y += y;
                ++s.pixels;
            }
    if (s.pixels) {
        s.x /= double(s.pixels);
        s.y /= double(s.pixels);
    }
    return s;
}

} // namespace

// The orbit camera, through the same input handlers the mouse uses: a drag orbits, R resets, a
// right drag pans so the object follows the pointer, shift + left drag pans too, and scrolling
// up zooms in.
TEST(Camera, DragScrollAndResetMoveTheView) {
    REQUIRE_XVFB();
    const fs::path dir = fresh_dir("camera");
    const RunResult r = run_window(
        kSample,
        {"--no-ui", "--size", "160x120", "--set", "spin=0", "--script",
         "frames 1; drag left 40,60 100,60; frames 1; key F12; frames 1; key R; frames 1; "
         "key F12; frames 1; drag right 80,60 100,60; frames 1; key F12; frames 1; key R; "
         "drag shift-left 80,60 80,40; scroll 2; frames 1; key F12; frames 1; close"},
        dir);
    expect_clean_exit(r);
    const img::Image headless = render(kSample, "camera-reference", {"--set", "spin=0"}, "160x120");
    ASSERT_FALSE(headless.empty());
    for (int i = 1; i <= 4; ++i)
        ASSERT_TRUE(fs::exists(dir / ("01_unlit-" + std::to_string(i) + ".png"))) << r.out;
    const img::Image orbited = img::load(dir / "01_unlit-1.png");
    const img::Image panned = img::load(dir / "01_unlit-3.png");
    const img::Image zoomed = img::load(dir / "01_unlit-4.png");

    EXPECT_GT(img::diff(orbited, headless, 1).over_tolerance, 100u) << "the drag did not orbit";
    expect_frame(dir / "01_unlit-2.png", headless); // R

    // The object's centre moved with the pointer, 20 pixels right (a few pixels of slack:
    // only the points at the target's depth follow the pointer exactly).
    const Silhouette start = silhouette(headless), right = silhouette(panned);
    EXPECT_NEAR(right.x - start.x, 20.0, 3.0);
    EXPECT_NEAR(right.y - start.y, 0.0, 1.0);
    // Shift-dragged 20 pixels up, then zoomed in: higher, and larger.
    const Silhouette up = silhouette(zoomed);
    EXPECT_LT(up.y - start.y, -15.0);
    EXPECT_NEAR(up.x - start.x, 0.0, 3.0);
    EXPECT_GT(double(up.pixels), 1.3 * double(start.pixels));
}

// In side-by-side views the pan follows the pointer in each: a view a quarter of the window
// wide, taller than wide, has a field of view of its own. 04 at 320x120 has four views of 80x120;
// the first one's sphere is dragged 10 pixels right and 10 up.
TEST(Camera, APanFollowsThePointerInASideBySideView) {
    REQUIRE_XVFB();
    const std::string sample = "04_lighting_components", size = "320x120";
    const fs::path dir = fresh_dir("camera-columns");
    const RunResult r = run_window(sample,
                                   {"--no-ui", "--size", size, "--script",
                                    "frames 1; drag right 40,60 50,50; frames 1; key F12; close"},
                                   dir);
    expect_clean_exit(r);
    const img::Image headless = render(sample, "camera-columns-reference", {}, size);
    ASSERT_FALSE(headless.empty());
    const fs::path shot = dir / (sample + "-1.png");
    ASSERT_TRUE(fs::exists(shot)) << r.out;
    const Silhouette start = silhouette(headless, 0, 80),
                     panned = silhouette(img::load(shot), 0, 80);
    ASSERT_GT(start.pixels, 1000u);
    EXPECT_NEAR(panned.x - start.x, 10.0, 1.5);
    EXPECT_NEAR(panned.y - start.y, -10.0, 1.5);
    // Off the view's centre a sphere's perspective image is a little wider.
    EXPECT_NEAR(double(panned.pixels), double(start.pixels), 0.03 * double(start.pixels))
        << "the pan should neither cut nor zoom the sphere";
}

// Every present mode shows the same frame; fifo (vsync) is the default.
TEST(PresentMode, EachModeShowsTheHeadlessFrame) {
    REQUIRE_XVFB();
    const img::Image headless =
        render(kSample, "window-mode-reference", {"--time", "0.5"}, "160x120");
    for (const char* mode : {"fifo", "fifo-relaxed", "mailbox", "immediate"}) {
        const fs::path output = artifact_dir(kSample) / (std::string("window-") + mode + ".png");
        fs::remove(output);
        const RunResult r =
            run_window(kSample, {"--no-ui", "--present-mode", mode, "--size", "160x120", "--time",
                                 "0.5", "--frames", "3", "--output", output.string()});
        expect_clean_exit(r);
        EXPECT_EQ(r.out.find("cannot present"), std::string::npos) << mode << ": " << r.out;
        expect_frame(output, headless);
    }
}

// As headless runs say it (cli_test), not as GLFW's missing surface extensions.
TEST(RuntimeErrors, NoVulkanDriverIsNamedInAWindowToo) {
    REQUIRE_XVFB();
    const RunResult r = run(
        kSample, {"--frames", "1"},
        {.set = {"VK_DRIVER_FILES=/nonexistent/icd.json", "VK_ICD_FILENAMES=/nonexistent/icd.json"},
         .unset = {"WAYLAND_DISPLAY"}});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("no Vulkan driver found"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

// The numbers of a window --benchmark's summary line, which is to name `size`.
struct BenchmarkSummary {
    unsigned frames = 0;
    double fps = 0, median_ms = 0, p95_ms = 0, max_ms = 0, startup_ms = 0, first_frame_ms = 0;
};
std::optional<BenchmarkSummary> benchmark_summary(const RunResult& r, const std::string& size) {
    const std::string start = "benchmark: sample=" + kSample + " size=" + size;
    const size_t at = r.out.find(start + " frames=");
    BenchmarkSummary s;
    if (at == std::string::npos ||
        std::sscanf(r.out.c_str() + at + start.size(),
                    " frames=%u fps=%lf median_ms=%lf p95_ms=%lf max_ms=%lf startup_ms=%lf "
                    "first_frame_ms=%lf\n",
                    &s.frames, &s.fps, &s.median_ms, &s.p95_ms, &s.max_ms, &s.startup_ms,
                    &s.first_frame_ms) != 7)
        return std::nullopt;
    return s;
}

// --benchmark in a window: frames back to back for the duration, then the same summary line as
// headless, with validation clean.
TEST(Benchmark, InAWindowPrintsTheSummaryAndExits) {
    REQUIRE_XVFB();
    const RunResult r = run_window(kSample, {"--no-ui", "--present-mode", "immediate", "--size",
                                             "160x120", "--benchmark", "--duration", "0.3"});
    expect_clean_exit(r);
    const std::optional<BenchmarkSummary> s = benchmark_summary(r, "160x120");
    ASSERT_TRUE(s) << r.out;
    EXPECT_GT(s->frames, 0u) << r.out;
}

// Time the window spends hidden is no frame's: counted, the 3 s hidden here would be the
// longest frame time.
TEST(Benchmark, InAWindowCountsNoHiddenTime) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const RunResult r = run_window(kSample,
                                   {"--no-ui", "--present-mode", "immediate", "--size", "160x120",
                                    "--benchmark", "--duration", "2"},
                                   {}, "hide:3");
    expect_clean_exit(r);
    const std::optional<BenchmarkSummary> s = benchmark_summary(r, "160x120");
    ASSERT_TRUE(s) << r.out;
    ASSERT_GT(s->frames, 0u) << r.out;
    ASSERT_NE(r.out.find("mapped again while running"), std::string::npos)
        << "the run ended before the window was shown again: " << r.out;
    EXPECT_LT(s->max_ms, 1500.0) << "the hidden time counted as a frame's: " << r.out;
    EXPECT_NE(r.err.find(kSample + ": warning: the window is hidden: the benchmark waits until it "
                                   "is shown again"),
              std::string::npos)
        << r.err;
}

// A window resized mid-run starts the measurement over at its new size, saying so: one summary
// of frames of two sizes would measure neither, and it names one size.
TEST(Benchmark, InAWindowStartsOverAtAResize) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const RunResult r = run_window(kSample,
                                   {"--no-ui", "--present-mode", "immediate", "--size", "160x120",
                                    "--benchmark", "--duration", "30"},
                                   {}, "resize-drawn:200,150");
    expect_clean_exit(r);
    EXPECT_NE(r.err.find(kSample +
                         ": warning: the window was resized to 200x150: the benchmark starts "
                         "over at that size"),
              std::string::npos)
        << r.err;
    const std::optional<BenchmarkSummary> s = benchmark_summary(r, "200x150");
    ASSERT_TRUE(s) << r.out;
    EXPECT_GT(s->frames, 0u) << r.out;
}

// The ways out of a running window, each from outside the process: status 0, no validation
// message, whatever the window was doing.
class Exit : public ::testing::TestWithParam<std::string> {};

TEST_P(Exit, IsCleanWithStatusZero) {
    REQUIRE_XVFB_AND_XDOTOOL();
    std::string action = GetParam();
    if (action == "close")
        action += std::string(":") + LIT_XCLOSE;
    const RunResult r = run_window(kSample, {"--size", "160x120"}, {}, action);
    expect_clean_exit(r);
    // The title names the sample (its frame time follows once it has been measured).
    EXPECT_NE(r.out.find("window title: 01_unlit - Without Lighting or Color"), std::string::npos)
        << r.out;
}

INSTANTIATE_TEST_SUITE_P(Window, Exit,
                         ::testing::Values("key:Escape", "signal:INT", "signal:TERM", "signal:HUP",
                                           "close"),
                         [](const auto& info) {
                             std::string name = info.param;
                             std::replace(name.begin(), name.end(), ':', '_');
                             return name;
                         });

// The ways a window is lost from outside, as errors: another X client destroys it (xdotool's
// windowclose) or kills the sample's connection to the server (windowkill). Each ends with
// status 1 and one line naming the problem, where Xlib's own handlers print several lines.
class Lost : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(Lost, IsOneLineAndStatusOne) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const auto [command, problem] = GetParam();
    const RunResult r =
        run_window(kSample, {"--size", "160x120"}, {}, std::string("xdotool:") + command);
    EXPECT_EQ(r.exit_code, 1) << r.command << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(std::string("01_unlit: error: ") + problem, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Window, Lost,
    ::testing::Values(std::pair{"windowclose", "the X server refused a request on the window"},
                      std::pair{"windowkill", "the connection to the X server"}),
    [](const auto& info) { return std::string(info.param.first); });

// A window's standard output that cannot be written (a full disk): the window runs its frames,
// and the run then fails, saying so in one line. (SIGPIPE is ignored in a window, so this is
// also what a closed pipe gives.)
TEST(Streams, StandardOutputThatFailsFailsTheRun) {
    REQUIRE_XVFB();
    const RunResult r = run(
        kSample, {"--validation", "--size", "160x120", "--frames", "3"},
        {.unset = {"WAYLAND_DISPLAY"}, .wrapper = {"sh", "-c", "exec \"$@\" >/dev/full", "sh"}});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err, "01_unlit: error: cannot write to standard output\n");
}

// Held down for longer than the X server waits before it repeats a key, a toggle acts once and a
// key that moves the light moves it again and again.
TEST(Keys, OnlyMovesRepeatWhenHeld) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const RunResult r = run_window("06_diffuse", {"--size", "160x120"}, {}, "hold:2,Left");
    expect_clean_exit(r);
    size_t toggles = 0, moves = 0;
    for (size_t at = 0; (at = r.out.find("\ndiffuse_term=", at)) != std::string::npos; ++at)
        ++toggles;
    for (size_t at = 0; (at = r.out.find("\nlight_position=", at)) != std::string::npos; ++at)
        ++moves;
    EXPECT_EQ(toggles, 1u) << r.out;
    EXPECT_GT(moves, 3u) << r.out;
}

namespace {

// The frames a 400x300 window drew, from x_driver's "LABEL N" (N the bytes the sample wrote: a
// frame presented is its pixels written to the X server); -1, and a failure, when not said.
long frames_said(const RunResult& r, const std::string& label = "bytes written: ") {
    const size_t at = r.out.find(label);
    EXPECT_NE(at, std::string::npos) << label << "\n" << r.out;
    return at == std::string::npos ? -1L
                                   : std::stol(r.out.substr(at + label.size())) / (400 * 300 * 4);
}

} // namespace

// A window with nothing new to show draws nothing: half a second idle draws no frame, while the
// sample animating (01's cube spins unless spin is 0), or presenting without vsync, draws back to
// back; with a field open for typing and the pointer away, only the caret blinks, drawn ten times
// a second. Frames are counted, not CPU time, which a machine busy with other tests shares out:
// the idle and caret counts do not depend on it. (01's spin slider is at 120,130 of its panel.)
TEST(Idle, AWindowWithNothingNewToShowDrawsNothing) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const auto frames = [](std::vector<std::string> args, const std::string& action = "idle:0.5") {
        args.insert(args.end(), {"--size", "400x300"});
        const RunResult r = run_window(kSample, std::move(args), {}, action);
        expect_clean_exit(r);
        return frames_said(r);
    };
    const long idle = frames({"--set", "spin=0"});
    const long spinning = frames({});
    const long unsynced = frames({"--set", "spin=0", "--present-mode", "immediate"});
    const long typing = frames({"--set", "spin=0"}, "idle-typing:120,130,0.5");
    EXPECT_GE(idle, 0);
    EXPECT_LE(idle, 1) << "frames drawn idle";
    // Back to back: some 200 unloaded, down to 17 seen with other tests busy on every core; more
    // than the caret's, in any case.
    EXPECT_GE(spinning, 8) << "frames drawn spinning";
    EXPECT_GE(unsynced, 8) << "frames drawn with --present-mode immediate";
    // Five, give or take the one in progress; two seen with the machine loaded three times over,
    // its timed wake-ups late. More than idle, in any case.
    EXPECT_GE(typing, 2) << "frames drawn for the caret";
    EXPECT_LE(typing, 7) << "frames drawn for the caret";
}

// A tooltip appears once the pointer has rested half a second on a widget, with no event to
// draw its frame: the window draws until it is shown, then nothing more. (01's spin slider, which
// has one, is at 120,130 of its panel.)
TEST(Idle, ATooltipIsDrawnWhenItsDelayEnds) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const RunResult r =
        run_window(kSample, {"--size", "400x300", "--set", "spin=0"}, {}, "idle-hover:120,130,0.8");
    expect_clean_exit(r);
    EXPECT_GE(frames_said(r), 1) << "no frame drawn to show the tooltip";
    EXPECT_LE(frames_said(r, "bytes written after: "), 1) << "frames drawn with the tooltip shown";
}

// A key held down draws only what it changes: 06's 2 toggles the diffuse term once per press,
// and its X repeats draw nothing; Left moves the light on every repeat, each drawn.
TEST(Idle, AHeldKeyDrawsOnlyWhatItsRepeatsChange) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const auto frames = [](const std::string& key) {
        const RunResult r =
            run_window("06_diffuse", {"--size", "400x300"}, {}, "hold-idle:" + key + ",0.5");
        expect_clean_exit(r);
        return frames_said(r);
    };
    const long toggle = frames("2"), move = frames("Left");
    EXPECT_GE(toggle, 0);
    EXPECT_LE(toggle, 1) << "frames drawn with a toggle held down";
    // The X server repeats 25 times a second.
    EXPECT_GE(move, 5) << "frames drawn with a moving key held down";
}

// Esc while the overlay's colour picker is open is the picker's, which it closes; the next Esc
// is the window's and quits. (01's colour swatch is at 216,84 of its panel.)
TEST(Overlay, EscapeWithAPopupOpenClosesThePopup) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const RunResult r = run_window(kSample, {"--size", "400x300", "--set", "spin=0"}, {},
                                   "escape-after-click:216,84");
    expect_clean_exit(r);
    EXPECT_NE(r.out.find("running after Escape"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("running after a second Escape"), std::string::npos) << r.out;
}

// Keys tapped as fast typing taps them, faster than frames are drawn, all reach a typed-in
// field, in order, with the modifiers held at the time: "1 2 3", Backspace twice, End, Ctrl+A,
// "4 5", Left twice and Delete leave 5, and Enter ends the edit, which prints the value as a key's
// does. (09's shininess slider is at 120,159 of its panel.)
TEST(Overlay, QuickTapsInATypedInFieldAllCount) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const RunResult r = run_window(
        "09_specular", {"--size", "480x360"}, {},
        "play:ctrl-click 120,159;keys 1 2 3 BackSpace BackSpace End ctrl+a 4 5 Left Left Delete "
        "Return");
    expect_clean_exit(r);
    EXPECT_NE(r.out.find("\nshininess=5\n"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("running after Escape"), std::string::npos) << r.out;
}

// A slider over two decades and more is logarithmic: a click a tenth of the way along 09's
// shininess (1 to 512) gives a few units, where a linear one gave fifty. A click on a field of the
// light's position only selects it (dragged, the field moves a two-thousandth of the range a
// pixel); a slider's click put the light where it fell, up to 20 units away.
TEST(Overlay, AWideRangeIsLogarithmicAndAPositionIsDragged) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const RunResult r =
        run_window("09_specular", {"--size", "480x360"}, {}, "play:click 35,84;click 39,159");
    expect_clean_exit(r);
    EXPECT_EQ(r.out.find("light_position="), std::string::npos) << r.out;
    const std::string said = "\nshininess=";
    const size_t at = r.out.find(said);
    ASSERT_NE(at, std::string::npos) << r.out;
    const float shininess = std::stof(r.out.substr(at + said.size()));
    EXPECT_GT(shininess, 1.0f) << r.out;
    EXPECT_LT(shininess, 4.0f) << r.out;
}

// A click right after typing (here on the scene) ends the edit once the typing has gone in: the
// value typed is the one printed, and its digits are the field's, not the window's keys (3
// toggles 09's specular term).
TEST(Overlay, AClickRightAfterTypingEndsTheEditWithWhatWasTyped) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const RunResult r = run_window("09_specular", {"--size", "480x360"}, {},
                                   "play:ctrl-click 120,159;keys-click 420,300 ctrl+a 1 3 5");
    expect_clean_exit(r);
    EXPECT_NE(r.out.find("\nshininess=135\n"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("specular_term="), std::string::npos) << r.out;
}

// Tab moves the typing to the next field, and the keys after it go there, none to the window:
// in 10, a 1 typed into the green or the blue field would otherwise toggle the ambient term in
// the frame between two fields. Ctrl+A over the scene is no window key either (A would toggle the
// attenuation). (10's panel, folded at the start, unfolds at the arrow at 18,19; its red field
// of light_ambient is then at 47,107.)
TEST(Overlay, KeysAfterATabGoToTheNextField) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const RunResult r = run_window(
        "10_full_lighting", {}, {},
        "play:click 18,19;ctrl-click 47,107;keys ctrl+a 0 period 4 Tab 1 Tab 1 Return;keys ctrl+a");
    expect_clean_exit(r);
    EXPECT_NE(r.out.find("\nlight_ambient=0.4,1,1\n"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("ambient_term="), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("attenuation="), std::string::npos) << r.out;
}

// A value typed in, then a click on one of the panel's key buttons: the click ends the edit,
// whose value is printed, then the key's. (In 10 at 800x600, the panel unfolds at 18,19, then
// Keys at 40,476; the x field of light_position is at 50,84, and the Right button at 38,521.)
TEST(Overlay, AKeyButtonAfterATypedValuePrintsBoth) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const RunResult r =
        run_window("10_full_lighting", {}, {},
                   "play:click 18,19;click 40,476;ctrl-click 50,84;keys ctrl+a 5;click 38,521");
    expect_clean_exit(r);
    EXPECT_NE(r.out.find("\nlight_position=5,1.6,1.4\nlight_position=5.25,1.6,1.4\n"),
              std::string::npos)
        << r.out;
}

// A colour component typed out of range is clamped, as a slider's value is: 2 typed into the red
// field makes red 1. (01's red field is at 40,84 of its panel.)
TEST(Overlay, ATypedColourOutOfRangeIsClamped) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const RunResult r =
        run_window(kSample, {"--size", "400x300", "--set", "color=0.5,0.5,0.5", "--set", "spin=0"},
                   {}, "play:ctrl-click 40,84;keys 2 Return");
    expect_clean_exit(r);
    EXPECT_NE(r.out.find("\ncolor=1,0.5,0.5\n"), std::string::npos) << r.out;
}

// A key that steps a parameter and wraps around covers the parameter's whole range: 19's T
// goes from 15 to 16, then back to 1, and 20's P from 3 to 4, then back to 0 (each press prints
// the value it set).
TEST(Keys, SteppingKeysGoThroughTheWholeRange) {
    REQUIRE_XVFB();
    struct Case {
        std::string sample, key, start;
        std::vector<std::string> said;
    };
    const Case cases[] = {
        {"19_programmable_lighting", "T", "bands=15", {"bands=16", "bands=1"}},
        {"20_shadow_mapping", "P", "pcf_radius=3", {"pcf_radius=4", "pcf_radius=0"}}};
    for (const Case& c : cases) {
        const RunResult r = run_window(
            c.sample, {"--no-ui", "--set", c.start, "--script",
                       "frames 1; key " + c.key + "; frames 1; key " + c.key + "; close"});
        expect_clean_exit(r);
        const std::string name = c.start.substr(0, c.start.find('=') + 1);
        std::vector<std::string> said;
        std::istringstream lines(r.out);
        for (std::string line; std::getline(lines, line);)
            if (line.rfind(name, 0) == 0)
                said.push_back(line);
        EXPECT_EQ(said, c.said) << r.out;
    }
}

// Zoomed in as far as the wheel goes, the eye stays outside the object, which then fills the
// frame (inside it, the frame was all background).
TEST(Camera, ZoomingInStopsOutsideTheObject) {
    REQUIRE_XVFB();
    for (const std::string id : {"09_specular", "21_gltf_model"}) {
        const fs::path dir = fresh_dir("zoom-" + id);
        const RunResult r = run_window(id,
                                       {"--no-ui", "--size", "160x120", "--script",
                                        "frames 1; scroll 60; frames 1; key F12; frames 1; close"},
                                       dir);
        expect_clean_exit(r);
        const fs::path shot = dir / (id + "-1.png");
        ASSERT_TRUE(fs::exists(shot)) << r.out;
        const img::Image frame = img::load(shot);
        const img::Rgba background = to_rgba8({0.08f, 0.08f, 0.10f}); // lit::Sample's default
        size_t shown = 0;
        for (int y = 0; y < frame.height; ++y)
            for (int x = 0; x < frame.width; ++x)
                shown += frame.at(x, y) != background;
        EXPECT_GT(shown, size_t(frame.width * frame.height) * 9 / 10)
            << id << ": zoomed all the way in, the object should fill the frame";
    }
}

// A window made larger than the device's largest image (16384 pixels a side on lavapipe, the
// tests' driver) cannot have a swapchain: it is made smaller, with a warning, and the run goes
// on at the largest size (F12 after the resize saves a frame that wide).
TEST(WindowResize, LargerThanTheDevicesLargestImageIsMadeSmaller) {
    REQUIRE_XVFB_AND_XDOTOOL();
    const fs::path dir = fresh_dir("too-large");
    const RunResult r =
        run_window("09_specular", {"--no-ui", "--size", "160x120"}, dir, "resize:16385,120");
    expect_clean_exit(r);
    EXPECT_NE(r.err.find("09_specular: warning: a window of 16385x120 pixels is larger than this "
                         "device's largest image, 16384 pixels a side: made smaller"),
              std::string::npos)
        << r.err;
    const fs::path shot = dir / "09_specular-1.png";
    ASSERT_TRUE(fs::exists(shot)) << r.out << r.err;
    const img::Image frame = img::load(shot);
    EXPECT_EQ(frame.width, 16384);
    EXPECT_EQ(frame.height, 120);
}

// A scroll with the pointer over the panel is the panel's, even when the pointer has only just
// got there (Dear ImGui learns where the pointer is at the next frame): the camera stays put.
TEST(Overlay, AScrollOverThePanelLeavesTheCameraAlone) {
    REQUIRE_XVFB();
    const fs::path dir = fresh_dir("scroll-over-panel");
    // The zero-length drags put the script's pointer at 20,20, inside the panel, then at
    // 460,340, outside it.
    const RunResult r =
        run_window(kSample,
                   {"--size", "480x360", "--set", "spin=0", "--script",
                    "frames 1; ui-state; key F12; frames 1; drag left 20,20 20,20; scroll 5; "
                    "frames 1; key F12; frames 1; drag left 460,340 460,340; scroll 5; frames 1; "
                    "key F12; frames 1; close"},
                   dir);
    expect_clean_exit(r);
    const std::optional<PanelRect> rect = panel_rect(r.out);
    ASSERT_TRUE(rect && rect->x < 20 && rect->y < 20 && rect->x + rect->w > 20 &&
                rect->y + rect->h > 20 && rect->x + rect->w < 460 && rect->y + rect->h < 340)
        << "the panel should hold 20,20 and not 460,340: " << r.out;
    // The scene outside the panel (the panel itself shows the frame time, which changes).
    const img::Mask scene = [&](int px, int py) { return !rect->covers(px, py); };
    const img::Image before = img::load(dir / "01_unlit-1.png");
    const img::Image over_panel = img::load(dir / "01_unlit-2.png");
    const img::Image elsewhere = img::load(dir / "01_unlit-3.png");
    const img::DiffReport still = img::diff(over_panel, before, 0, scene);
    EXPECT_EQ(still.over_tolerance, 0u) << "a scroll over the panel zoomed the camera";
    EXPECT_GT(still.compared, size_t(before.width * before.height / 4)) << still.describe();
    EXPECT_GT(img::diff(elsewhere, before, 1, scene).over_tolerance, 500u)
        << "a scroll away from the panel should zoom";
}

// Shrunk to 1x1 and grown again, the window shows the whole panel: none of it left off the top
// left corner, where the tiny window had pushed it.
TEST(Overlay, ComesBackIntoViewAfterTheWindowWasTiny) {
    REQUIRE_XVFB();
    const RunResult r = run_window(kSample, {"--size", "480x360", "--script",
                                             "frames 2; size 1x1; frames 2; size 480x360; "
                                             "frames 2; ui-state; close"});
    expect_clean_exit(r);
    const std::optional<PanelRect> rect = panel_rect(r.out);
    ASSERT_TRUE(rect) << r.out;
    EXPECT_GE(rect->x, 0.0f) << r.out;
    EXPECT_GE(rect->y, 0.0f) << r.out;
}

// A panel taller than the window scrolls inside it, ending above the window's bottom edge by the
// margin it keeps at the top (10's parameters alone are over 400 pixels tall; a `ui` step
// unfolds its panel, folded at the start).
TEST(Overlay, EndsAboveTheWindowsBottomEdge) {
    REQUIRE_XVFB();
    const RunResult r =
        run_window("10_full_lighting", {"--size", "640x300", "--script",
                                        "frames 1; ui shininess=32; frames 3; ui-state; close"});
    expect_clean_exit(r);
    const std::optional<PanelRect> rect = panel_rect(r.out);
    ASSERT_TRUE(rect) << r.out;
    EXPECT_GT(rect->h, 200.0f) << r.out;
    EXPECT_LE(rect->y + rect->h, 300.0f - rect->y) << r.out;
}

// Where the frame compares columns (13's five spheres), the panel starts folded to its title
// bar, off the first column, and shows no widgets; a `ui` edit unfolds it, as a click on its
// arrow does.
TEST(Overlay, StartsFoldedOverColumns) {
    REQUIRE_XVFB();
    const RunResult r =
        run_window("13_more_polygons",
                   {"--script", "frames 2; ui-state; ui shininess=64; frames 3; ui-state; close"});
    expect_clean_exit(r);
    const std::vector<std::string> lines = ui_lines(r.out);
    const auto second = std::find_if(lines.begin() + 1, lines.end(), [](const std::string& l) {
        return l.rfind("ui window ", 0) == 0;
    });
    ASSERT_NE(second, lines.end()) << r.out;
    const std::vector<std::string> folded(lines.begin(), second), unfolded(second, lines.end());
    const std::optional<PanelRect> title = panel_rect(r.out);
    ASSERT_TRUE(title) << r.out;
    EXPECT_LT(title->h, 30.0f) << "a title bar alone: " << r.out;
    for (const std::string& line : folded)
        EXPECT_NE(line.rfind("ui param ", 0), 0u) << "no widget shows while folded: " << r.out;
    EXPECT_TRUE(has_line(unfolded, "ui param shininess slider 64")) << r.out;
}

// A sample's key says what it changed, one NAME=VALUE line each, which --set takes back.
TEST(Keys, SayWhatTheyChangedAsSetTakesIt) {
    REQUIRE_XVFB();
    const std::string id = "20_shadow_mapping";
    const RunResult r =
        run_window(id, {"--no-ui", "--size", "160x120", "--script",
                        "frames 1; key P; key B; key Right; key PageUp; frames 1; close"});
    expect_clean_exit(r);
    std::vector<std::string> said;
    std::istringstream out(r.out);
    for (std::string line; std::getline(out, line);)
        if (line.find('=') != std::string::npos && line.find(' ') == std::string::npos)
            said.push_back(line);
    ASSERT_EQ(said.size(), 4u) << r.out; // P, B and two light moves
    EXPECT_EQ(said[0], "pcf_radius=2");
    EXPECT_EQ(said[1], "depth_bias=off");
    EXPECT_EQ(said[2].rfind("light_position=", 0), 0u) << said[2];
    EXPECT_NE(said[3], said[2]) << "the second move should say the new position";
    std::vector<std::string> args = {"--headless", "--size", "32x24", "--output",
                                     (fresh_dir("keys-said") / "frame.ppm").string()};
    for (const std::string& line : said)
        args.insert(args.end(), {"--set", line});
    const RunResult back = run(id, args);
    EXPECT_EQ(back.exit_code, 0) << back.err;
}
