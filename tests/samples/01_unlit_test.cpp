// 01_unlit: the frame holds exactly two colours, and the object covers exactly the pixels whose
// centre ray hits the cube.
#include "harness.hpp"
#include "raycast.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;

namespace {

const glm::vec3 kBackground{0.08f, 0.08f, 0.10f}; // lit::Sample's default clear colour

// Renders with `args` and checks the frame against the ray-cast cube at `time`, `spin`.
void expect_silhouette(const std::string& tag, const std::vector<std::string>& args,
                       glm::vec3 color, glm::vec3 background, float time, float spin) {
    const img::Image frame = render(LIT_SAMPLE_ID, tag, args);
    ASSERT_FALSE(frame.empty());
    const img::Rgba object = to_rgba8(color), clear = to_rgba8(background);

    // Exactly two colours: the object's and the background's.
    const auto histogram = img::histogram(frame);
    EXPECT_EQ(histogram.size(), 2u) << "distinct colours in " << tag;
    EXPECT_TRUE(histogram.count(object))
        << "no pixel has the object colour " << img::to_string(object);
    EXPECT_TRUE(histogram.count(clear))
        << "no pixel has the background colour " << img::to_string(clear);

    // Coverage: away from the silhouette, a pixel is the object exactly when its centre ray
    // hits the cube.
    const lit::MeshData cube = unlit::mesh();
    const glm::mat4 model = unlit::model(time, spin);
    size_t compared = 0, wrong = 0, hits = 0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const PixelHit hit = cast_pixel(unlit::camera(), full_frame(frame), cube, model, x, y);
            hits += hit.centre.has_value();
            if (!hit.interior_object)
                continue;
            ++compared;
            const img::Rgba want = hit.centre ? object : clear;
            if (frame.at(x, y) != want && ++wrong <= 5)
                ADD_FAILURE() << tag << ": pixel (" << x << ", " << y << ") is "
                              << img::to_string(frame.at(x, y)) << ", expected "
                              << img::to_string(want);
        }
    EXPECT_EQ(wrong, 0u) << "of " << compared << " interior pixels";
    const double covered = img::coverage(frame, clear);
    const double expected = double(hits) / (frame.width * frame.height);
    EXPECT_NEAR(covered, expected, 0.01) << "object coverage vs the ray-cast cube";
    EXPECT_GT(expected, 0.15) << "the scene should show the cube large";
}

} // namespace

TEST(Unlit, DefaultFrameIsTheSilhouette) {
    expect_silhouette("default", {}, unlit::default_color, kBackground, 0, unlit::default_spin);
}

TEST(Unlit, ColorParameterColoursTheObject) {
    expect_silhouette("red", {"--set", "color=1,0,0", "--set", "background=0,0,0.5"}, {1, 0, 0},
                      {0, 0, 0.5f}, 0, unlit::default_spin);
}

TEST(Unlit, TimeTurnsTheCube) {
    expect_silhouette("time", {"--time", "1.3"}, unlit::default_color, kBackground, 1.3f,
                      unlit::default_spin);
    expect_silhouette("spin", {"--time", "1", "--set", "spin=-2"}, unlit::default_color,
                      kBackground, 1.0f, -2.0f);
}
