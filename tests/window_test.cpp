// The window path: each sample opens a window under Xvfb, presents a few frames, and the frame
// it read back from the swapchain equals its headless frame.
#include "harness.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;
namespace fs = std::filesystem;

namespace {

bool have_xvfb() {
    return std::system("command -v xvfb-run >/dev/null 2>&1") == 0;
}

class Window : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(Window, PresentedFrameEqualsHeadlessFrame) {
    if (!have_xvfb())
        GTEST_SKIP() << "xvfb-run is not installed";
    const std::string id = GetParam();
    const std::string size = "192x96";
    const img::Image headless = render(id, "window-reference", {"--time", "0.5"}, size);
    ASSERT_FALSE(headless.empty());

    const fs::path output = artifact_dir(id) / "window.png";
    fs::remove(output);
    const RunResult r = run(id,
                            {"--validation", "--size", size, "--time", "0.5", "--frames", "4",
                             "--output", output.string()},
                            {.unset = {"WAYLAND_DISPLAY"},
                             .wrapper = "xvfb-run -a -s '-screen 0 640x480x24 -nolisten tcp'"});
    ASSERT_EQ(r.exit_code, 0) << r.command << "\n" << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    ASSERT_TRUE(fs::exists(output)) << r.out;
    const img::Image windowed = img::load(output);
    ASSERT_EQ(windowed.width, headless.width);
    ASSERT_EQ(windowed.height, headless.height);
    const img::DiffReport d = img::diff(windowed, headless, 1);
    EXPECT_EQ(d.over_tolerance, 0u) << d.describe();
}

INSTANTIATE_TEST_SUITE_P(Samples, Window,
                         ::testing::Values("01_unlit", "02_flat_shading", "03_smooth_shading"));
