// 06_diffuse: every pixel is max(L.N, 0) x diffuse_light x diffuse_material as the oracle
// evaluates it, and past the terminator the object is black, not background.
#include "harness.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;

namespace {

void check(const std::string& tag, const std::vector<std::string>& args, const PointLight& l,
           const Material& m, bool diffuse_on = true) {
    const img::Image frame = render(LIT_SAMPLE_ID, tag, args);
    ASSERT_FALSE(frame.empty());
    const MeshData sphere = lighting::sphere();
    const OrbitCamera camera = lighting::camera();
    const oracle::Light light = to_oracle(l);
    const oracle::Expected expected = oracle::expect(
        camera, full_frame(frame), frame.width, frame.height, {{&sphere}},
        oracle::equation(light, to_oracle(m), {false, diffuse_on, false}, camera.eye()));
    oracle::expect_agreement(frame, expected, tag, artifact_dir(LIT_SAMPLE_ID));
    expect_exact_agreement(frame, expected, tag);

    // Past the terminator (L.N <= 0) there is no light at all: exactly zero. The background is
    // not black, so these are object pixels drawn black.
    const auto dark = past_terminator(expected, light);
    size_t lit_there = 0;
    for (auto [x, y] : dark) {
        const img::Rgba c = frame.at(x, y);
        if ((c.r || c.g || c.b) && ++lit_there <= 5)
            ADD_FAILURE() << tag << ": pixel (" << x << ", " << y << ") with L.N <= 0 is "
                          << img::to_string(c) << ", should be black";
    }
    EXPECT_EQ(lit_there, 0u) << "of " << dark.size() << " pixels past the terminator";
    EXPECT_GT(dark.size(), 150u) << tag << ": the view should show the unlit side";
}

} // namespace

TEST(Diffuse, DefaultFrameAndHelp) {
    check("default", {}, lighting::light(), lighting::material());
    // --help lists the lecture quantities the sample takes and its window keys.
    expect_parameters(LIT_SAMPLE_ID,
                      {"light_position", "light_diffuse", "material_diffuse", "diffuse_term"},
                      {"2", "Left", "Right", "Up", "Down", "PageUp", "PageDown"});
}

TEST(Diffuse, LightFromBehindOnTheLeft) {
    PointLight light = lighting::light();
    light.position = {-2.5f, 1.0f, -2.0f};
    check("behind-left", set("light_position", light.position), light, lighting::material());
}

TEST(Diffuse, OtherColours) {
    PointLight light = lighting::light();
    Material material = lighting::material();
    light.diffuse = {0.9f, 0.8f, 0.5f};
    material.diffuse = {0.2f, 0.6f, 0.9f};
    light.position = {1.0f, -2.0f, 3.0f}; // from below, so a different terminator too
    check("colours-below",
          set("light_diffuse", light.diffuse) + set("material_diffuse", material.diffuse) +
              set("light_position", light.position),
          light, material);
}

TEST(Diffuse, TermSwitchedOffLeavesTheSphereBlack) {
    check("off", set("diffuse_term", false), lighting::light(), lighting::material(), false);
}
