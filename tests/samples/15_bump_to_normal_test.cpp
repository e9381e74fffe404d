// 15_bump_to_normal: the compute shader's normal map equals a CPU reference computed from the
// same height map with the same central differences and clamp-to-edge rule, texel for texel.
#include "harness.hpp"
#include "scene.hpp"

#include <algorithm>
#include <fstream>
#include <glm/glm.hpp>
#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;
namespace fs = std::filesystem;

namespace {

const fs::path kHeightMap = fs::path(LIT_SOURCE_ASSET_DIR) / bump_to_normal::kDefaultHeightMap;

// The normal of the height field h(u, v) * strength, from the formula: central differences
// (h[x+1] - h[x-1]) / 2 with coordinates clamped at the edges, n = (-s du, s dv, 1) normalised
// (y flips because rows run down the image while the map's +y points up).
img::Image reference(const img::Image& heights, float strength) {
    img::Image out = img::Image::filled(heights.width, heights.height, {});
    auto h = [&](int x, int y) {
        x = std::clamp(x, 0, heights.width - 1);
        y = std::clamp(y, 0, heights.height - 1);
        return heights.at(x, y).r / 255.0f;
    };
    for (int y = 0; y < heights.height; ++y)
        for (int x = 0; x < heights.width; ++x) {
            const float du = (h(x + 1, y) - h(x - 1, y)) / 2;
            const float dv = (h(x, y + 1) - h(x, y - 1)) / 2;
            const glm::vec3 n = glm::normalize(glm::vec3(-strength * du, strength * dv, 1));
            const glm::vec3 e = n * 0.5f + 0.5f;
            out.at(x, y) = {uint8_t(std::lround(e.x * 255)), uint8_t(std::lround(e.y * 255)),
                            uint8_t(std::lround(e.z * 255)), 255};
        }
    return out;
}

// Runs the sample on `height_map` and returns the normal map it wrote.
img::Image normal_map(const std::string& tag, const fs::path& height_map,
                      const std::vector<std::string>& extra = {}) {
    const fs::path out = artifact_dir(LIT_SAMPLE_ID) / (tag + "-normals.png");
    fs::remove(out);
    std::vector<std::string> args{"--height-map", height_map.string(), "--output-normal-map",
                                  out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const img::Image frame = render(LIT_SAMPLE_ID, tag, args, "128x64");
    EXPECT_FALSE(frame.empty());
    if (!fs::exists(out)) {
        ADD_FAILURE() << "no normal map at " << out;
        return {};
    }
    return img::load(out);
}

void expect_matches_reference(const std::string& tag, const fs::path& height_map, float strength) {
    const img::Image gpu =
        normal_map(tag, height_map, {"--set", "strength=" + std::to_string(strength)});
    ASSERT_FALSE(gpu.empty());
    const img::Image cpu = reference(img::load(height_map), strength);
    const img::DiffReport d = img::diff(gpu, cpu, 1);
    EXPECT_EQ(d.over_tolerance, 0u) << tag << ": " << d.describe();
    // Every decoded normal is a unit vector pointing out of the surface (z > 0): the blue tint.
    for (const img::Rgba& t : gpu.pixels) {
        const glm::vec3 n = glm::vec3(t.r, t.g, t.b) / 255.0f * 2.0f - 1.0f;
        ASSERT_NEAR(glm::length(n), 1.0f, 0.02f) << tag << ": " << img::to_string(t);
        ASSERT_GT(n.z, 0.0f) << tag << ": " << img::to_string(t);
    }
}

fs::path write_height_map(const std::string& name, int w, int h,
                          const std::function<uint8_t(int, int)>& f) {
    img::Image image = img::Image::filled(w, h, {});
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const uint8_t v = f(x, y);
            image.at(x, y) = {v, v, v, 255};
        }
    const fs::path path = artifact_dir(LIT_SAMPLE_ID) / name;
    img::save(image, path);
    return path;
}

// Panel i shows its 256x256 texture on a 256x256 viewport: texel (x, y) at pixel (x, y + top),
// in every colour channel, row 0 at the top. In a frame taller than that, the maps are centred
// unstretched, the background above and below them.
void expect_maps_at(const img::Image& frame, int top) {
    const img::Image heights = img::load(kHeightMap);
    const img::Image normals = reference(heights, bump_to_normal::kDefaultStrength);
    size_t wrong = 0;
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x)
            for (const auto& [panel, texture] : {std::pair{0, &heights}, std::pair{1, &normals}}) {
                const img::Rgba got = frame.at(256 * panel + x, y + top), want = texture->at(x, y);
                if (std::max({std::abs(got.r - want.r), std::abs(got.g - want.g),
                              std::abs(got.b - want.b)}) > 1 &&
                    ++wrong <= 5)
                    ADD_FAILURE() << "panel " << panel << " pixel " << x << "," << y + top << " is "
                                  << img::to_string(got) << ", its texel is "
                                  << img::to_string(want);
            }
    EXPECT_EQ(wrong, 0u) << "pixels unlike their texel";
    size_t not_background = 0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x)
            if ((y < top || y >= top + 256) && frame.at(x, y) != frame.at(0, 0))
                ++not_background;
    EXPECT_EQ(not_background, 0u) << "pixels drawn outside the maps";
}

} // namespace

TEST(BumpToNormal, BundledHeightMapMatchesTheReference) {
    expect_matches_reference("default", kHeightMap, bump_to_normal::kDefaultStrength);
    expect_matches_reference("steep", kHeightMap, 12.0f);
    expect_matches_reference("gentle", kHeightMap, 0.75f);
}

TEST(BumpToNormal, EdgesClampAndOddSizesWork) {
    // A diagonal ramp on a 37x23 map: every texel slopes, and the borders use the clamp rule.
    const fs::path ramp = write_height_map("height-ramp.png", 37, 23, [](int x, int y) {
        return uint8_t(std::min(255, 3 * x + 5 * y));
    });
    expect_matches_reference("ramp", ramp, 6.0f);
}

TEST(BumpToNormal, ConstantHeightGivesStraightUpNormals) {
    const fs::path flat = write_height_map("height-flat.png", 16, 16, [](int, int) { return 77; });
    const img::Image gpu = normal_map("flat", flat);
    ASSERT_FALSE(gpu.empty());
    // (0, 0, 1) encodes as (0.5, 0.5, 1.0): 0.5 * 255 = 127.5 rounds to 128 either side.
    const auto histogram = img::histogram(gpu);
    ASSERT_EQ(histogram.size(), 1u);
    const img::Rgba t = histogram.begin()->first;
    EXPECT_NEAR(t.r, 127.5, 0.5);
    EXPECT_NEAR(t.g, 127.5, 0.5);
    EXPECT_EQ(t.b, 255);
}

TEST(BumpToNormal, ThePanelsShowTheHeightAndTheNormalMap) {
    const img::Image frame = render(LIT_SAMPLE_ID, "panels", {}, "512x256");
    ASSERT_FALSE(frame.empty());
    expect_maps_at(frame, 0);
    const img::Image tall = render(LIT_SAMPLE_ID, "panels-tall", {}, "512x400");
    ASSERT_FALSE(tall.empty());
    expect_maps_at(tall, 72);
    EXPECT_NE(tall.at(0, 0), tall.at(0, 72))
        << "the background is the map's colour, " << img::to_string(tall.at(0, 0));
}

// Two flat images have no camera to orbit, pan, zoom or reset: --help, which the window prints
// too, offers the window's other controls alone.
TEST(BumpToNormal, HelpOffersNoCameraControls) {
    const RunResult r = run(LIT_SAMPLE_ID, {"--help"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const std::string controls = r.out.substr(r.out.find("Window controls:"));
    EXPECT_NE(controls.find("H or F1"), std::string::npos) << controls;
    for (const char* camera : {"left drag", "shift drag", "scroll", "reset the camera"})
        EXPECT_EQ(controls.find(camera), std::string::npos) << camera << " in\n" << controls;
}

TEST(BumpToNormal, BadPathsAreNamed) {
    const fs::path missing = artifact_dir(LIT_SAMPLE_ID) / "no-such-height.png";
    RunResult r = run(LIT_SAMPLE_ID, {"--headless", "--height-map", missing.string(), "--output",
                                      (artifact_dir(LIT_SAMPLE_ID) / "x.png").string()});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("no-such-height.png: no such file"), std::string::npos) << r.err;

    // Cut short: one line (under the sanitizers, no leak report after it).
    const fs::path cut = artifact_dir(LIT_SAMPLE_ID) / "height-cut.png";
    {
        std::ifstream in(kHeightMap, std::ios::binary);
        const std::string png{std::istreambuf_iterator<char>(in), {}};
        std::ofstream(cut, std::ios::binary) << png.substr(0, png.size() / 3);
    }
    r = run(LIT_SAMPLE_ID, {"--headless", "--height-map", cut.string(), "--output",
                            (artifact_dir(LIT_SAMPLE_ID) / "x.png").string()});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err, std::string(LIT_SAMPLE_ID) + ": error: cannot read " + cut.string() +
                         ": the PNG data is cut short\n");

    r = run(LIT_SAMPLE_ID, {"--headless", "--output-normal-map", "/nonexistent/dir/n.png"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("/nonexistent/dir"), std::string::npos) << r.err;

    r = run(LIT_SAMPLE_ID, {"--height-map"});
    EXPECT_EQ(r.exit_code, 2) << r.err;

    // The normal map would overwrite the frame: a relative and an absolute path to one new file,
    // the default output (15_bump_to_normal.png in the working directory), and a link to the
    // frame's file; or either would overwrite the height map.
    const fs::path dir = artifact_dir(LIT_SAMPLE_ID) / "same";
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::create_symlink("same.png", dir / "link.png");
    fs::copy_file(kHeightMap, dir / "heights.png");
    const std::string in_dir = (dir / "same.png").string();
    struct Clash {
        std::vector<std::string> args;
        std::string said;
    };
    for (const Clash& c : std::initializer_list<Clash>{
             {{"--output", "same.png", "--output-normal-map", in_dir},
              "--output-normal-map " + in_dir + " is the file the frame is written to"},
             {{"--output-normal-map", (dir / "15_bump_to_normal.png").string()},
              "is the file the frame is written to"},
             {{"--output", "same.png", "--output-normal-map", "link.png"},
              "--output-normal-map link.png is the file the frame is written to"},
             {{"--height-map", "heights.png", "--output-normal-map", "./heights.png"},
              "--output-normal-map ./heights.png is the file --height-map reads"},
             {{"--height-map", "heights.png", "--output", "heights.png"},
              "the frame's file heights.png is the file --height-map reads"}}) {
        std::vector<std::string> args = c.args;
        args.push_back("--headless");
        r = run(LIT_SAMPLE_ID, args, {.cwd = dir});
        EXPECT_EQ(r.exit_code, 2) << r.err;
        EXPECT_NE(r.err.find(c.said), std::string::npos) << r.err;
    }
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2)
        << "nothing written";
    EXPECT_EQ(img::load(dir / "heights.png").pixels, img::load(kHeightMap).pixels);
    fs::remove(dir / "link.png");
    fs::remove(dir / "heights.png");
    // Given twice, the last one is in effect, and the first clashes with nothing.
    r = run(LIT_SAMPLE_ID,
            {"--headless", "--size", "32x24", "--output", "same.png", "--output-normal-map",
             "same.png", "--output-normal-map", "normals.png"},
            {.cwd = dir});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "same.png") && fs::exists(dir / "normals.png"));
    fs::remove(dir / "same.png");
    fs::remove(dir / "normals.png");

    // A benchmark writes nothing, its normal map neither: refused rather than ignored.
    r = run(LIT_SAMPLE_ID, {"--headless", "--benchmark", "--duration", "0.1", "--output-normal-map",
                            (dir / "n.png").string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--benchmark writes nothing: it takes no --output-normal-map"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::is_empty(dir)) << "nothing written";

    // A file wider than the suite reads (16384, lavapipe's largest image too): refused before its
    // pixels are decoded.
    const fs::path wide = write_height_map("height-wide.png", 16385, 1, [](int, int) { return 0; });
    r = run(LIT_SAMPLE_ID, {"--headless", "--validation", "--height-map", wide.string(), "--output",
                            (artifact_dir(LIT_SAMPLE_ID) / "x.png").string()});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("height-wide.png: it is 16385x1, larger than 16384 pixels a side"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

// Under --batch, standard output holds the replies alone: the normal map, written when the
// batch ends, is reported on standard error.
TEST(BumpToNormal, UnderBatchTheNormalMapIsReportedOnStderr) {
    const fs::path dir = artifact_dir(LIT_SAMPLE_ID);
    const fs::path frame = dir / "batch-frame.ppm", normals = dir / "batch-normals.png";
    fs::remove(normals);
    const fs::path requests = dir / "batch-requests.txt";
    std::ofstream(requests) << "--output\n" << frame.string() << "\n--size\n64x32\n\n";
    const RunResult r = run(LIT_SAMPLE_ID, {"--batch", "--output-normal-map", normals.string()},
                            {.input = requests});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "done " + frame.string() + " validation_messages=0\n");
    EXPECT_NE(r.err.find("wrote normal map " + normals.string() + " (256x256)"), std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::exists(normals));
}
