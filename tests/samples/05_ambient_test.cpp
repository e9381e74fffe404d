// 05_ambient: the object is one uniform colour, ambient_light x ambient_material, wherever the
// light is.
#include "harness.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;

namespace {

const glm::vec3 kBackground{0.08f, 0.08f, 0.10f}; // lit::Sample's default clear colour

void check(const std::string& tag, const std::vector<std::string>& args, const PointLight& l,
           const Material& m, bool ambient_on = true) {
    const img::Image frame = render(LIT_SAMPLE_ID, tag, args);
    ASSERT_FALSE(frame.empty());
    const MeshData sphere = lighting::sphere();
    const OrbitCamera camera = lighting::camera();
    const oracle::Light light = to_oracle(l);
    const oracle::Expected expected = oracle::expect(
        camera, full_frame(frame), frame.width, frame.height, {{&sphere}},
        oracle::equation(light, to_oracle(m), {ambient_on, false, false}, camera.eye()));
    oracle::expect_agreement(frame, expected, tag, artifact_dir(LIT_SAMPLE_ID));

    // No direction, so nothing varies: every pixel whose centre ray hits the sphere, its
    // silhouette included, has the one colour; the rest is background.
    const img::Rgba object =
        to_rgba8(ambient_on ? oracle::ambient_term(light, to_oracle(m)) : glm::vec3(0));
    const img::Rgba clear = to_rgba8(kBackground);
    std::map<img::Rgba, size_t> on_object;
    size_t wrong_background = 0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            if (expected.at(x, y).object >= 0)
                ++on_object[frame.at(x, y)];
            else if (expected.at(x, y).interior && frame.at(x, y) != clear)
                ++wrong_background;
        }
    ASSERT_EQ(on_object.size(), 1u)
        << tag << ": the object should be one colour, it has " << on_object.size();
    const img::Rgba got = on_object.begin()->first;
    EXPECT_LE(std::max({std::abs(got.r - object.r), std::abs(got.g - object.g),
                        std::abs(got.b - object.b)}),
              1)
        << tag << ": object is " << img::to_string(got) << ", ambient_light x ambient_material is "
        << img::to_string(object);
    EXPECT_GT(on_object.begin()->second, 3000u) << "pixels on the sphere";
    EXPECT_EQ(wrong_background, 0u) << tag << ": pixels off the sphere that are not background";
}

} // namespace

TEST(Ambient, DefaultFrameIsOneDimColourAndHelp) {
    check("default", {}, lighting::light(), lighting::material());
    // --help lists the lecture quantities the sample takes and its window keys.
    expect_parameters(LIT_SAMPLE_ID,
                      {"light_ambient", "material_ambient", "light_position", "ambient_term"},
                      {"1", "Left", "Right", "Up", "Down", "PageUp", "PageDown"});
}

TEST(Ambient, OtherColours) {
    // An ambient material unlike the diffuse one, so using the wrong material shows.
    PointLight light = lighting::light();
    Material material = lighting::material();
    light.ambient = {0.4f, 0.5f, 0.6f};
    material.ambient = {0.9f, 0.3f, 0.6f};
    check("colours",
          set("light_ambient", light.ambient) + set("material_ambient", material.ambient), light,
          material);
}

TEST(Ambient, MovingTheLightChangesNothing) {
    PointLight light = lighting::light();
    light.position = {-3.0f, -2.0f, 4.0f};
    check("light-moved", set("light_position", light.position), light, lighting::material());
}

TEST(Ambient, TermSwitchedOffLeavesTheSphereBlack) {
    check("off", set("ambient_term", false), lighting::light(), lighting::material(), false);
}
