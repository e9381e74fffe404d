// The command line every sample shares, and how a sample fails: one line naming the problem,
// exit 2 for a bad command line, 1 for a runtime failure, never a crash or a hang.
#include "harness.hpp"

#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <sys/stat.h>

using namespace lit;
using namespace lit::test;
namespace fs = std::filesystem;

namespace {

const std::string kSample = "01_unlit";

std::string first_line(const std::string& s) {
    return s.substr(0, s.find('\n'));
}

void expect_usage_error(const std::vector<std::string>& args, const std::string& named) {
    const RunResult r = run(kSample, args);
    EXPECT_EQ(r.exit_code, 2) << r.command << "\n" << r.err;
    EXPECT_NE(first_line(r.err).find(named), std::string::npos)
        << "first line should name '" << named << "': " << first_line(r.err);
    // One line: the problem, and where the options are listed (not the whole usage, which
    // would scroll the problem out of sight).
    EXPECT_EQ(r.err, first_line(r.err) + "\n") << "one line: " << r.err;
    EXPECT_NE(r.err.find(kSample + " --help"), std::string::npos) << r.err;
}

// CLOCK_BOOTTIME, the clock of --benchmark's first_frame_at, in seconds.
double boottime_s() {
    timespec now{};
    clock_gettime(CLOCK_BOOTTIME, &now);
    return double(now.tv_sec) + double(now.tv_nsec) * 1e-9;
}

fs::path fresh_dir(const std::string& name) {
    fs::path dir = artifact_dir("cli") / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

} // namespace

TEST(CommandLine, HelpListsOptionsAndParameters) {
    const RunResult r = run(kSample, {"--help"});
    EXPECT_EQ(r.exit_code, 0);
    for (const char* option :
         {"--headless", "--output", "--size", "--frames", "--time", "--validation", "--set",
          "--present-mode", "--no-ui", "--screenshot-at", "--script", "--benchmark", "--duration",
          "--batch", "--help"})
        EXPECT_NE(r.out.find(option), std::string::npos) << option;
    for (const char* mode : {"fifo", "fifo-relaxed", "mailbox", "immediate"})
        EXPECT_NE(r.out.find(mode), std::string::npos) << mode;
    for (const char* control :
         {"orbit the camera", "reset the camera", "H or F1", "F12", "Esc", "SIGTERM"})
        EXPECT_NE(r.out.find(control), std::string::npos) << control;
    EXPECT_NE(r.out.find("Without Lighting or Color"), std::string::npos) << "title";
    for (const char* param : {"color", "background", "spin"})
        EXPECT_NE(r.out.find(std::string("  ") + param + "  "), std::string::npos) << param;
}

TEST(CommandLine, BadOptionsAreUsageErrors) {
    expect_usage_error({"--bogus"}, "--bogus");
    expect_usage_error({"--size"}, "--size");
    expect_usage_error({"--size", "0x0"}, "0x0");
    expect_usage_error({"--size", "-5x10"}, "-5x10");
    expect_usage_error({"--size", "100000x100000"}, "100000x100000");
    expect_usage_error({"--size", "garbage"}, "garbage");
    expect_usage_error({"--size", "10x"}, "--size 10x: expected WxH");
    expect_usage_error({"--size", "10x10x10"}, "--size 10x10x10: expected WxH");
    expect_usage_error({"--frames", "0"}, "--frames");
    expect_usage_error({"--frames", "many"}, "many");
    expect_usage_error({"--time", "soon"}, "soon");
    expect_usage_error({"--time", "1e39"}, "--time 1e39: out of range"); // no float holds it
    expect_usage_error({"--time", "3.4e38"}, "--time 3.4e38: must be -86400..86400 seconds");
    expect_usage_error({"--time", "-86401"}, "--time -86401: must be -86400..86400 seconds");
    expect_usage_error({"--time", "1e5000"}, "--time 1e5000: out of range");
    expect_usage_error({"--frames", "99999999999999999999"},
                       "--frames 99999999999999999999: out of range");
    expect_usage_error({"--size", "99999999999999999999x1"},
                       "--size 99999999999999999999x1: each side must be 1..16384");
    expect_usage_error({"--set", "spin=1e39"}, "--set spin=1e39: out of range -5..5");
    expect_usage_error({"--set", "spin=-inf"}, "--set spin=-inf: out of range -5..5");
    expect_usage_error({"--set", "spin=nan"}, "--set spin=nan: not a number");
    expect_usage_error({"--set", "color=1,1"}, "--set color=1,1: expected three numbers r,g,b");
    expect_usage_error({"--set", "color=1,x,1"}, "--set color=1,x,1: 'x' is not a number");
    // A newline in a value is written as an escape: the message stays one line.
    expect_usage_error({"--set", "spin=1\n2"}, "--set spin=1\\n2: not a number");
    // And so is a byte that is no UTF-8 (a terminal would show it as it pleases); UTF-8 is kept.
    expect_usage_error({"--set", "sp\xff\xc3in=1"}, "unknown parameter 'sp\\xff\\xc3in'");
    expect_usage_error({"--set", "sp\xc3\xa9=1"}, "unknown parameter 'sp\xc3\xa9'");
    expect_usage_error({"--script", " ; "}, "--script ' ; ': no steps");
    // Numbers as --set takes them: no sign "+", spaces or hexadecimal.
    for (const char* odd : {"+1", " 1", "0x1"})
        expect_usage_error({"--time", odd}, std::string("--time ") + odd + ": not a valid number");
    expect_usage_error({"--output"}, "--output");
    expect_usage_error({"--set", "nope=1"}, "nope");
    expect_usage_error({"--set", "spin=fast"}, "spin=fast");
    expect_usage_error({"--set", "spin=99"}, "out of range");
    expect_usage_error({"--set", "color=1,0"}, "color=1,0");
    expect_usage_error({"--set", "spin"}, "name=value");
    expect_usage_error({"--present-mode", "vsync"}, "vsync");
    expect_usage_error({"--present-mode"}, "--present-mode");
    expect_usage_error({"--screenshot-at", "0"}, "--screenshot-at 0");
    expect_usage_error({"--screenshot-at", "soon"}, "soon");
    expect_usage_error({"--screenshot-at", "1e9"},
                       "--screenshot-at 1e9: not a whole number, in digits");
    expect_usage_error({"--frames", "2.5"}, "--frames 2.5: not a whole number, in digits");
    expect_usage_error({"--screenshot-at", "-3"}, "-3");
    expect_usage_error({"--screenshot-at", "5", "--frames", "3"}, "--screenshot-at 5");
    expect_usage_error({"--frames", "3", "--screenshot-at", "5"}, "--frames 3");
    expect_usage_error({"--screenshot-at"}, "--screenshot-at");
    expect_usage_error({"--script", "frames 2; jump"}, "jump");
    expect_usage_error({"--script", "frames 0"}, "frames 0");
    expect_usage_error({"--script", "size 10"}, "size 10");
    expect_usage_error({"--script", "key NoSuchKey"}, "NoSuchKey");
    expect_usage_error({"--script", "ui nope=1"}, "nope");
    expect_usage_error({"--script", "ui spin=99"}, "out of range");
    expect_usage_error({"--script", "hide; key R; frames 2"}, "'frames 2': the window is hidden");
    expect_usage_error({"--script", "hide; size 64x48; show"},
                       "'size 64x48': the window is hidden");
    expect_usage_error({"--script", "hide; ui color=1,0,0; show"}, "the window is hidden");
    expect_usage_error({"--script", "hide; key F12; show"}, "'key F12': the window is hidden");
    expect_usage_error({"--script", "hide; ui-state; show"}, "'ui-state': the window is hidden");
    expect_usage_error({"--script", "frames 1; hide"}, "ends with the window hidden");
    expect_usage_error({"--script", "close; frames 1"},
                       "'frames 1': the window is closed by the step before ('close')");
    expect_usage_error({"--script", "key Escape; key R"},
                       "'key R': the window is closed by the step before ('key Escape')");
    // A window's options are refused headless, not ignored.
    expect_usage_error({"--headless", "--script", "frames 2"}, "--script drives a window");
    expect_usage_error({"--headless", "--present-mode", "immediate"},
                       "--present-mode is for a window");
    expect_usage_error({"--headless", "--no-ui"}, "--no-ui is for a window");
    // ... and a headless run's in a window.
    EXPECT_EQ(run(kSample, {"--stats"}, {.set = {"DISPLAY=:0"}}).err,
              kSample + ": --stats is for a headless run: it needs --headless (or no display) (" +
                  kSample + " --help lists the options)\n");
    // ... which Escape, like close, ends: this one is valid, and fails only for want of a display.
    EXPECT_EQ(run(kSample, {"--script", "frames 1; hide; key Escape"}, {.unset = {"DISPLAY"}})
                  .err.find("ends with the window hidden"),
              std::string::npos);
    expect_usage_error({"--script", "scroll nan"}, "'scroll nan'");
    expect_usage_error({"--script", "scroll 0x10"}, "'scroll 0x10'");
    expect_usage_error({"--script", "drag left 0x10,+1 1,1"}, "'drag left 0x10,+1 1,1'");
    expect_usage_error({"--script", "drag left inf,0 1,1"}, "'drag left inf,0 1,1'");
    expect_usage_error({"--headless", "--script", "frames 1"}, "--script");
}

TEST(CommandLine, BadBenchmarkOptionsAreUsageErrors) {
    expect_usage_error({"--benchmark", "--duration"}, "--duration");
    expect_usage_error({"--benchmark", "--duration", "soon"}, "soon");
    expect_usage_error({"--benchmark", "--duration", ""}, "--duration");
    expect_usage_error({"--benchmark", "--duration", "2s"}, "2s");
    expect_usage_error({"--benchmark", "--duration", "0"}, "--duration 0");
    expect_usage_error({"--benchmark", "--duration", "-1"}, "--duration -1");
    expect_usage_error({"--benchmark", "--duration", "0.05"}, "0.05");
    expect_usage_error({"--benchmark", "--duration", "1e9"}, "1e9");
    expect_usage_error({"--benchmark", "--duration", "inf"}, "inf");
    expect_usage_error({"--benchmark", "--duration", "nan"}, "nan");
    expect_usage_error({"--duration", "1"}, "only --benchmark");
    expect_usage_error({"--benchmark", "--frames", "3"}, "--benchmark");
    expect_usage_error({"--benchmark", "--output", "x.png"}, "--benchmark");
    expect_usage_error({"--benchmark", "--screenshot-at", "2"}, "--benchmark");
}

// One summary line whose figures agree with each other and with the clock outside the process:
// the measured frames at the rate given fill the duration, and start-up (from process start)
// fits inside the process's own wall time, with the warm-up and the measured time after it.
TEST(CommandLine, HeadlessBenchmarkPrintsOneConsistentSummary) {
    const fs::path dir = fresh_dir("benchmark");
    const double duration = 0.3;
    const double warm_up_ms = std::min(500.0, duration * 1000); // half a second, at most the run
    const auto began = std::chrono::steady_clock::now();
    const double spawned = boottime_s();
    const RunResult r =
        run(kSample,
            {"--headless", "--validation", "--benchmark", "--duration", "0.3", "--size", "64x48"},
            {.cwd = dir});
    const double wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
    const double exited = boottime_s();
    ASSERT_EQ(r.exit_code, 0) << r.command << "\n" << r.err;
    EXPECT_TRUE(fs::is_empty(dir)) << "a benchmark writes no frame";
    const size_t at = r.out.find("benchmark: ");
    ASSERT_NE(at, std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("benchmark: ", at + 1), std::string::npos) << "one line: " << r.out;
    std::map<std::string, std::string> f;
    std::istringstream line(r.out.substr(at + 11, r.out.find('\n', at) - at - 11));
    for (std::string field; line >> field;)
        f[field.substr(0, field.find('='))] = field.substr(field.find('=') + 1);
    EXPECT_EQ(f["sample"], kSample);
    EXPECT_EQ(f["size"], "64x48");
    const double frames = std::stod(f["frames"]), fps = std::stod(f["fps"]);
    const double median = std::stod(f["median_ms"]), p95 = std::stod(f["p95_ms"]);
    const double startup = std::stod(f["startup_ms"]), first = std::stod(f["first_frame_ms"]);
    ASSERT_GT(frames, 0);
    // The frames counted last until the duration is reached, so past it by at most the last
    // frame's time (fps is printed to 0.1).
    const double measured = frames / fps, max = std::stod(f["max_ms"]);
    const double rounding = measured * 0.05 / fps;
    EXPECT_GE(measured, duration - rounding) << r.out;
    EXPECT_LE(measured, duration + max / 1000 + rounding) << r.out;
    EXPECT_GT(median, 0);
    EXPECT_LE(median, p95);
    EXPECT_LE(p95, max) << r.out;
    EXPECT_GT(first, 0);
    EXPECT_LT(first, startup);
    // Process start comes before `began` only by the fork; the kernel's clock counts in 10 ms.
    EXPECT_LT(startup + warm_up_ms + duration * 1000, wall_ms + 20) << r.out;
    // The first frame's moment, on the clock read here: after the spawn by the start-up the
    // kernel's clock gives (its start is rounded down to 10 ms; the spawn comes a little before
    // the start), and before the exit by at least the warm-up and the measured time.
    const double since_spawn_ms = (std::stod(f["first_frame_at"]) - spawned) * 1000;
    EXPECT_GE(since_spawn_ms, startup - 10.5) << r.out;
    EXPECT_LE(since_spawn_ms, startup + 100) << r.out;
    EXPECT_GT((exited - spawned) * 1000 - since_spawn_ms, warm_up_ms + duration * 1000) << r.out;
}

TEST(CommandLine, HeadlessScreenshotAtWritesThatFrame) {
    const fs::path dir = fresh_dir("screenshot-at");
    const RunResult r = run(kSample,
                            {"--headless", "--validation", "--size", "64x48", "--time", "0.5",
                             "--screenshot-at", "3", "--frames", "4"},
                            {.cwd = dir});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    const fs::path png = dir / (kSample + ".png");
    EXPECT_NE(r.out.find(png.string()), std::string::npos) << "says where: " << r.out;
    ASSERT_TRUE(fs::exists(png));
    const img::Image frame = render(kSample, "screenshot-at-reference", {"--time", "0.5"}, "64x48");
    ASSERT_FALSE(frame.empty());
    EXPECT_EQ(img::diff(img::load(png), frame, 0).over_tolerance, 0u);
}

// Also with only a Wayland display: Debian's libglfw3, which the suite builds with, opens X11
// windows alone.
TEST(CommandLine, WithoutADisplayItRendersHeadlessIntoTheWorkingDirectory) {
    for (const std::vector<std::string>& set :
         {std::vector<std::string>{}, std::vector<std::string>{"WAYLAND_DISPLAY=wayland-0"}}) {
        const fs::path dir = fresh_dir("no-display");
        const RunResult r = run(kSample, {"--size", "64x48"},
                                {.set = set, .unset = {"DISPLAY", "WAYLAND_DISPLAY"}, .cwd = dir});
        EXPECT_EQ(r.exit_code, 0) << r.err;
        const fs::path png = dir / (kSample + ".png");
        ASSERT_TRUE(fs::exists(png));
        EXPECT_NE(r.out.find(png.string()), std::string::npos) << "says where: " << r.out;
        const img::Image image = img::load(png);
        EXPECT_EQ(image.width, 64);
        EXPECT_EQ(image.height, 48);
    }
}

// Before rendering, and before the device: with no driver to be found, the output's problem is
// the one said.
TEST(RuntimeErrors, OutputPathProblemsFailBeforeRendering) {
    const fs::path dir = fresh_dir("bad-output");
    std::ofstream(dir / "file.png") << "a file";
    ASSERT_EQ(mkfifo((dir / "fifo.png").c_str(), 0644), 0);
    fs::create_symlink("loop.png", dir / "loop.png"); // a link to itself
    const std::string long_name(300, 'c');
    for (const auto& [bad, why] : {
             std::pair{dir / "missing" / "x.png",
                       "directory " + (dir / "missing").string() + " does not exist"},
             std::pair{dir, std::string("it is a directory")},
             std::pair{dir / "file.png" / "x.png",
                       (dir / "file.png").string() + " is not a directory"},
             std::pair{dir / "fifo.png", std::string("it is not a regular file")},
             std::pair{dir / "loop.png", std::string(std::strerror(ELOOP))},
             std::pair{dir / (long_name + ".png"), std::string(std::strerror(ENAMETOOLONG))},
             // OpenImageIO's Zfile writer takes one channel, and says so only when it writes.
             std::pair{dir / "x.zfile", std::string("Zfile only supports 1 channel, not 3")},
             // OpenImageIO's PNM writer would put P6 colour data under these names.
             std::pair{dir / "x.pgm",
                       std::string(".pgm holds grey levels, and the image is in colour: write "
                                   ".ppm")},
             std::pair{dir / "x.pbm",
                       std::string(".pbm holds grey levels, and the image is in colour: write "
                                   ".ppm")},
         }) {
        const RunResult r = run(kSample, {"--headless", "--output", bad.string()},
                                {.set = {"VK_DRIVER_FILES=/nonexistent/icd.json"}});
        EXPECT_EQ(r.exit_code, 1) << bad << "\n" << r.err;
        EXPECT_EQ(r.err, kSample + ": error: cannot write " + bad.string() + ": " + why + "\n");
    }
    EXPECT_FALSE(fs::exists(dir / "missing"));
    EXPECT_TRUE(fs::is_fifo(dir / "fifo.png")) << "the pipe is left as it was";
    EXPECT_TRUE(fs::is_symlink(dir / "loop.png")) << "and the link";
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().extension(), ".png") << "left behind: " << e.path();
}

// A write that fails says why, as the system does: here the file size limit (512 bytes), as a full
// disk would (SIGXFSZ ignored, so the write fails rather than the process). Also in the formats
// OpenImageIO writes, whose writers end the process (libjpeg), report success with the file cut
// short (BMP), or write only to a named file (SGI).
TEST(RuntimeErrors, AFailedWriteSaysWhy) {
    const fs::path dir = fresh_dir("write-fails");
    for (const char* name : {"x.ppm", "x.png", "x.jpg", "x.bmp", "x.sgi"}) {
        const RunResult r =
            run(kSample, {"--headless", "--size", "400x300", "--output", (dir / name).string()},
                {.wrapper = {"sh", "-c", "trap '' XFSZ; ulimit -f 1; exec \"$@\"", "sh"}});
        EXPECT_EQ(r.exit_code, 1) << r.err;
        EXPECT_EQ(r.err, kSample + ": error: cannot write " + (dir / name).string() + ": " +
                             std::strerror(EFBIG) + "\n");
    }
    EXPECT_TRUE(fs::is_empty(dir)) << "no partial file left";
}

// --output through a symbolic link writes the file it links to, and leaves the link.
TEST(CommandLine, OutputThroughALinkWritesItsTarget) {
    const fs::path dir = fresh_dir("output-link");
    fs::create_directory(dir / "frames");
    fs::create_symlink("frames/target.png", dir / "link.png");
    const RunResult r =
        run(kSample, {"--headless", "--size", "64x48", "--output", "link.png"}, {.cwd = dir});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
    ASSERT_TRUE(fs::is_regular_file(dir / "frames" / "target.png"));
    const img::Image frame = render(kSample, "output-link-reference", {}, "64x48");
    ASSERT_FALSE(frame.empty());
    EXPECT_EQ(img::diff(img::load(dir / "frames" / "target.png"), frame, 0).over_tolerance, 0u);
}

// With validation too: what the loader says of the missing driver is not repeated.
TEST(RuntimeErrors, NoVulkanDriver) {
    const fs::path out = fresh_dir("no-driver") / "x.png";
    for (const bool validation : {false, true}) {
        std::vector<std::string> args{"--headless", "--output", out.string()};
        if (validation)
            args.push_back("--validation");
        const RunResult r = run(kSample, args,
                                {.set = {"VK_DRIVER_FILES=/nonexistent/icd.json",
                                         "VK_ICD_FILENAMES=/nonexistent/icd.json"}});
        EXPECT_EQ(r.exit_code, 1) << r.err;
        EXPECT_NE(r.err.find("no Vulkan driver found"), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
        EXPECT_FALSE(fs::exists(out)) << "no file at the output path";
    }
}

// SIGINT two seconds into a run of many frames, during setup or while rendering: the run ends
// with status 0, as a window's does, saying that nothing was written. One signal: without
// --foreground, timeout signals its process group as well, and the second signal's default
// action (by design: a stuck sample can still be stopped) would end the run with 130.
TEST(RuntimeErrors, SignalBeforeTheFrameIsWrittenIsSaid) {
    const fs::path out = fresh_dir("signal") / "x.ppm";
    const RunResult r =
        run(kSample,
            {"--headless", "--size", "16x16", "--frames", "100000000", "--output", out.string()},
            {.wrapper = {"timeout", "--foreground", "--preserve-status", "-s", "INT", "2"}});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("01_unlit: stopped by a signal before frame 100000000; nothing written"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));
}

// Started with SIGHUP ignored (nohup), a run outlives the terminal; with SIGINT ignored (as a
// script's background job is: `sh` ignores it there), a Ctrl-C meant for the script. Neither
// stops it; SIGTERM still does.
TEST(RuntimeErrors, IgnoredSignalsStayIgnored) {
    const fs::path out = fresh_dir("nohup") / "x.ppm";
    const RunResult r =
        run(kSample,
            {"--headless", "--size", "16x16", "--frames", "100000000", "--output", out.string()},
            {.wrapper = {"sh", "-c",
                         "trap '' HUP; \"$@\" & p=$!; sleep 0.3; kill -HUP $p; kill -INT $p; "
                         "sleep 0.3; kill -0 $p 2>/dev/null && echo alive after SIGHUP and SIGINT; "
                         "kill -TERM $p; wait $p",
                         "sh"}});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("alive after SIGHUP and SIGINT"), std::string::npos) << r.out << r.err;
}

TEST(RuntimeErrors, HelpThatCannotBeWrittenFails) {
    const RunResult r =
        run(kSample, {"--help"}, {.wrapper = {"sh", "-c", "exec \"$@\" >/dev/full", "sh"}});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("cannot write the help: No space left on device"), std::string::npos)
        << r.err;
}

// The same for a run's own lines (where its frame went) and for --batch's requests: a standard
// stream that fails (a full disk, a closed pipe) fails the run, in one line.
TEST(RuntimeErrors, StandardStreamsThatFailAreSaid) {
    const fs::path dir = fresh_dir("streams");
    RunResult r =
        run(kSample, {"--headless", "--size", "32x32", "--output", (dir / "x.ppm").string()},
            {.wrapper = {"sh", "-c", "exec \"$@\" >/dev/full", "sh"}});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err, "01_unlit: error: cannot write to standard output\n");
    // A reader that went away (a `| head` that has read enough): said as well, not SIGPIPE.
    r = run(kSample, {"--headless", "--size", "32x32", "--output", (dir / "y.ppm").string()},
            {.wrapper = {"bash", "-c", "\"$@\" | (exec 0<&-); exit ${PIPESTATUS[0]}", "bash"}});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err, "01_unlit: error: cannot write to standard output\n");
    r = run(kSample, {"--batch"}, {.input = dir});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err,
              "01_unlit: error: cannot read the requests from standard input: Is a directory\n");
}

TEST(RuntimeErrors, DisplaySetButNoXServer) {
    const RunResult r =
        run(kSample, {"--frames", "1"}, {.set = {"DISPLAY=:97"}, .unset = {"WAYLAND_DISPLAY"}});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("cannot open a window"), std::string::npos) << r.err;
}

TEST(Determinism, IdenticalAcrossRenderingThreadCounts) {
    // lavapipe splits the frame into tiles rendered by LP_NUM_THREADS threads; the result must
    // not depend on how many.
    std::vector<img::Image> frames;
    for (const char* threads : {"1", "2", "8"}) {
        const std::string out =
            (artifact_dir("cli") / (std::string("threads-") + threads + ".ppm")).string();
        const RunResult r = run(
            "03_smooth_shading",
            {"--headless", "--validation", "--size", "240x80", "--time", "0.8", "--output", out},
            {.set = {std::string("LP_NUM_THREADS=") + threads}});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        frames.push_back(img::load(out));
    }
    for (size_t i = 1; i < frames.size(); ++i)
        EXPECT_TRUE(frames[i].pixels == frames[0].pixels)
            << img::diff(frames[i], frames[0], 0).describe();
}

TEST(Determinism, TwoRunsAreBitIdentical) {
    const img::Image a = render_alone("03_smooth_shading", "run-a", {"--time", "0.8"}, "240x80");
    const img::Image b = render_alone("03_smooth_shading", "run-b", {"--time", "0.8"}, "240x80");
    ASSERT_FALSE(a.empty());
    EXPECT_TRUE(a.pixels == b.pixels) << img::diff(a, b, 0).describe();
}

// Runs kSample with --batch and `requests` (each a list of options) on standard input, written
// to `dir`.
RunResult run_batch(const fs::path& dir, const std::vector<std::vector<std::string>>& requests,
                    const std::vector<std::string>& wrapper = {}) {
    const fs::path input = dir / "requests.txt";
    std::ofstream(input) << [&] {
        std::string text;
        for (const auto& request : requests) {
            for (const std::string& arg : request)
                text += arg + "\n";
            text += "\n";
        }
        return text;
    }();
    return run(kSample, {"--batch", "--validation"}, {.wrapper = wrapper, .input = input});
}

// Each request is the frame of a command line with the same options: the parameters and the
// size of one request do not carry over to the next.
TEST(Batch, EachRequestIsTheFrameOfItsOwnCommandLine) {
    const fs::path dir = fresh_dir("batch");
    const std::vector<std::string> red{"--set", "color=1,0,0", "--time", "0.5"};
    // Three frames, two in flight, as a headless run renders them; the last one is written.
    std::vector<std::string> first{
        "--output", (dir / "red.ppm").string(), "--size", "64x48", "--frames", "3"};
    first.insert(first.end(), red.begin(), red.end());
    const RunResult r = run_batch(dir, {first, {"--output", (dir / "default.ppm").string()}});
    ASSERT_EQ(r.exit_code, 0) << r.command << "\n" << r.err;
    EXPECT_NE(r.out.find("done " + (dir / "red.ppm").string() + " validation_messages=0\n"),
              std::string::npos)
        << r.out;

    const img::Image alone_red = render_alone(kSample, "batch-red", red, "64x48");
    const img::Image alone_default = render_alone(kSample, "batch-default", {}, "800x600");
    const img::Image batch_red = img::load(dir / "red.ppm");
    const img::Image batch_default = img::load(dir / "default.ppm");
    ASSERT_FALSE(alone_red.empty());
    ASSERT_FALSE(alone_default.empty());
    EXPECT_TRUE(batch_red.pixels == alone_red.pixels)
        << img::diff(batch_red, alone_red, 0).describe();
    ASSERT_EQ(batch_default.width, 800);
    EXPECT_TRUE(batch_default.pixels == alone_default.pixels)
        << img::diff(batch_default, alone_default, 0).describe();
}

// A request it cannot render is answered with the reason, and the process goes on.
TEST(Batch, BadRequestIsAnsweredAndTheNextOneRenders) {
    const fs::path dir = fresh_dir("batch-bad");
    const std::string good = (dir / "good.ppm").string();
    const RunResult r = run_batch(
        dir, {{"--output", (dir / "a.ppm").string(), "--set", "bogus=1"},
              {"--size", "64x48"},
              {"--output", (dir / "b.ppm").string(), "--stats"},
              {"--output", "/nonexistent-dir/c.ppm"},
              {"--output", (dir / std::string("d\0.ppm", 6)).string()},
              {"--output", (dir / "e.ppm").string(), "--set", "color=" + std::string(100000, '9')},
              {"--output", (dir / "f.ppm").string(), "--batch"},
              {"--output", (dir / "h.ppm").string(), "--benchmark"},
              {"--output", (dir / "g.ppm").string(), "--set", "color=" + std::string(3 << 20, '9')},
              // Windows line ends, the blank line too
              {"--output\r", good + "\r", "--size\r", "64x48\r", "\r"}});
    EXPECT_EQ(r.exit_code, 0) << r.command << "\n" << r.err;
    std::istringstream replies(r.out);
    std::vector<std::string> lines;
    for (std::string line; std::getline(replies, line);)
        lines.push_back(line);
    ASSERT_EQ(lines.size(), 10u) << r.out.substr(0, 2000);
    EXPECT_EQ(lines[0].rfind("error: ", 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find("bogus"), std::string::npos) << lines[0];
    for (int i : {1, 2})
        EXPECT_EQ(lines[size_t(i)].rfind("error: a request takes --output PATH", 0), 0u)
            << lines[size_t(i)];
    EXPECT_NE(lines[3].find("/nonexistent-dir"), std::string::npos) << lines[3];
    EXPECT_EQ(lines[4], "error: a request line holds a NUL byte");
    // A reason quoting a 100 kB value is cut short, saying so.
    EXPECT_EQ(lines[5].rfind("error: --set color=999", 0), 0u) << lines[5].substr(0, 100);
    EXPECT_LT(lines[5].size(), 500u);
    EXPECT_NE(lines[5].find(" more bytes)"), std::string::npos) << lines[5].substr(0, 500);
    // --batch or --benchmark in a request is the request's error, not the whole run's with
    // --output
    for (int i : {6, 7})
        EXPECT_EQ(lines[size_t(i)],
                  "error: a request takes --output PATH, and --size, --time, --set or --frames");
    EXPECT_EQ(lines[8], "error: a request line is longer than 1 MiB");
    EXPECT_EQ(lines[9], "done " + good + " validation_messages=0");
    EXPECT_TRUE(fs::exists(good));
    EXPECT_FALSE(fs::exists(dir / "a.ppm") || fs::exists(dir / "b.ppm") || fs::exists(dir / "d") ||
                 fs::exists(dir / "e.ppm") || fs::exists(dir / "f.ppm") ||
                 fs::exists(dir / "g.ppm") || fs::exists(dir / "h.ppm"));
}

// The end of a --batch wrapper script that started the sample as $p, its replies going to "$0":
// SIGTERM once the first request is done (and the next under way), then the replies, and the
// sample's status.
const std::string kTermOnceDone =
    "n=0; until grep -q done \"$0\" || [ $n -ge 600 ]; do sleep 0.05; n=$((n+1)); done; "
    "sleep 0.3; kill -TERM $p; wait $p; s=$?; cat \"$0\"; exit $s";

// A signal during a request ends the run, and the request still gets its answer.
TEST(Batch, SignalDuringARequestIsAnswered) {
    const fs::path dir = fresh_dir("batch-signal");
    const RunResult r = run_batch(
        dir,
        {{"--output", (dir / "first.ppm").string(), "--size", "16x16"},
         {"--output", (dir / "long.ppm").string(), "--size", "16x16", "--frames", "100000000"}},
        // SIGTERM once the first is done and the second under way (given its standard input
        // explicitly, as an asynchronous command's would be /dev/null; its SIGINT is ignored)
        {"sh", "-c", "exec 3<&0; \"$@\" <&3 > \"$0\" & p=$!; " + kTermOnceDone,
         (dir / "replies.txt").string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "done " + (dir / "first.ppm").string() +
                         " validation_messages=0\nerror: stopped by a signal before frame "
                         "100000000; nothing written\n");
    EXPECT_FALSE(fs::exists(dir / "long.ppm"));
}

// A signal while a request is read (its blank line has not come) answers it too.
TEST(Batch, SignalWhileARequestIsReadIsAnswered) {
    const fs::path dir = fresh_dir("batch-signal-reading");
    const fs::path input = dir / "requests.txt";
    std::ofstream(input) << "--output\n"
                         << (dir / "first.ppm").string() << "\n--size\n16x16\n\n"
                         << "--output\n"
                         << (dir / "second.ppm").string() << "\n";
    // The requests go through a pipe the script keeps open, so the second one stays unfinished.
    const RunResult r =
        run(kSample, {"--batch", "--validation"},
            {.wrapper = {"sh", "-c",
                         "mkfifo \"$0.fifo\"; \"$@\" < \"$0.fifo\" > \"$0\" & p=$!; "
                         "exec 4> \"$0.fifo\"; cat >&4; " +
                             kTermOnceDone,
                         (dir / "replies.txt").string()},
             .input = input});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "done " + (dir / "first.ppm").string() +
                         " validation_messages=0\nerror: stopped by a signal before frame 1; "
                         "nothing written\n");
    EXPECT_FALSE(fs::exists(dir / "second.ppm"));
}

TEST(Batch, TakesNoOptionsOfAWholeRun) {
    expect_usage_error({"--batch", "--output", "x.png"}, "--batch");
    expect_usage_error({"--batch", "--benchmark"}, "--batch");
}

TEST(RuntimeErrors, MissingOrDamagedShaderIsNamed) {
    // A copy of the executable with no shaders/ beside its bin/ directory, then with its vertex
    // shader damaged: cut short, cut after its first instruction, and not SPIR-V at all.
    const fs::path root = fresh_dir("no-shaders");
    fs::create_directories(root / "bin");
    fs::copy_file(sample_path(kSample), root / "bin" / kSample);
    const std::string exe = (root / "bin" / kSample).string();
    auto expect_named = [&](const std::string& why) {
        const RunResult r =
            run_command(exe, {"--headless", "--validation", "--output", (root / "x.ppm").string()});
        EXPECT_EQ(r.exit_code, 1) << why << "\n" << r.err;
        EXPECT_NE(r.err.find("01_unlit.vert.spv " + why), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
        EXPECT_FALSE(fs::exists(root / "x.ppm"));
    };
    expect_named("not found (was the project built?)");

    const fs::path shaders = sample_path(kSample).parent_path().parent_path() / "shaders";
    fs::copy(shaders, root / "shaders");
    const fs::path vert = root / "shaders" / "01_unlit.vert.spv";
    std::string spirv;
    {
        std::ifstream in(vert, std::ios::binary);
        spirv.assign(std::istreambuf_iterator<char>(in), {});
    }
    // Missing beside the others: a name no shader has (a new sample's typo), not a build.
    fs::remove(vert);
    expect_named("not found (the build compiled no shaders/01_unlit.vert: is the name right, and "
                 "was the project built since?)");
    ASSERT_GT(spirv.size(), 200u);
    auto write_vert = [&](const std::string& bytes) {
        std::ofstream(vert, std::ios::binary | std::ios::trunc) << bytes;
    };
    write_vert(spirv.substr(0, 100)); // the header and part of the first instructions
    expect_named("is not a whole SPIR-V module");
    // Five header words and the first instruction, whole: a module with nothing in it.
    write_vert(spirv.substr(0, 20 + 4 * (uint8_t(spirv[22]) | uint8_t(spirv[23]) << 8)));
    expect_named("is not a whole SPIR-V module");
    write_vert(std::string(400, 'x'));
    expect_named("is not a whole SPIR-V module");
    fs::remove(vert);
    fs::create_directory(vert);
    expect_named("cannot be read (it is a directory)");
}

// A shader of the framework's is named as a sample's own: 16's normal map is computed by 15's
// compute shader, after the height map's upload was submitted. The run waits for that upload
// before destroying its image (the validation layer would report it in use otherwise).
TEST(RuntimeErrors, MissingNormalMapShaderIsNamed) {
    const std::string sample = "16_normal_mapping";
    const fs::path root = fresh_dir("no-compute-shader");
    const fs::path build = sample_path(sample).parent_path().parent_path();
    fs::create_directories(root / "bin");
    fs::copy_file(sample_path(sample), root / "bin" / sample);
    fs::copy(build / "shaders", root / "shaders");
    ASSERT_TRUE(fs::remove(root / "shaders" / "15_bump_to_normal.comp.spv"));
    fs::create_directory_symlink(build / "assets", root / "assets");
    const RunResult r = run_command(
        (root / "bin" / sample).string(),
        {"--headless", "--validation", "--size", "64x48", "--output", (root / "x.ppm").string()});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("15_bump_to_normal.comp.spv not found"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}
