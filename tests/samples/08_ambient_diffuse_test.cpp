// 08_ambient_diffuse: sphere and floor are ambient + attenuation x diffuse as the oracle
// evaluates it, and past the terminator only the ambient colour is left.
#include "harness.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;

namespace {

void check(const std::string& tag, const std::vector<std::string>& args, const PointLight& l,
           const Material& m, Terms terms = {}) {
    const img::Image frame = render(LIT_SAMPLE_ID, tag, args);
    ASSERT_FALSE(frame.empty());
    const MeshData sphere = together::sphere(), floor = together::floor();
    const OrbitCamera camera = together::camera();
    const oracle::Light light = to_oracle(l, terms);
    terms.specular = false; // 08 has no specular term
    const oracle::Expected expected =
        oracle::expect(camera, full_frame(frame), frame.width, frame.height,
                       {{&sphere}, {&floor, together::floor_model()}},
                       oracle::equation(light, to_oracle(m), to_oracle(terms), camera.eye()));
    oracle::expect_agreement(frame, expected, tag, artifact_dir(LIT_SAMPLE_ID));
    expect_exact_agreement(frame, expected, tag);

    // The unlit side of the sphere is the ambient colour, unattenuated.
    const img::Rgba ambient =
        to_rgba8(terms.ambient ? oracle::ambient_term(light, to_oracle(m)) : glm::vec3(0));
    const auto dark = past_terminator(expected, light);
    size_t wrong = 0;
    for (auto [x, y] : dark) {
        const img::Rgba c = frame.at(x, y);
        if (std::max({std::abs(c.r - ambient.r), std::abs(c.g - ambient.g),
                      std::abs(c.b - ambient.b)}) > 1 &&
            ++wrong <= 5)
            ADD_FAILURE() << tag << ": pixel (" << x << ", " << y << ") past the terminator is "
                          << img::to_string(c) << ", ambient is " << img::to_string(ambient);
    }
    EXPECT_EQ(wrong, 0u);
    EXPECT_GT(dark.size(), 100u) << tag << ": the view should show the unlit side";
}

} // namespace

TEST(AmbientDiffuse, DefaultFrameAndHelp) {
    check("default", {}, together::light(), together::material());
    // --help lists the lecture quantities the sample takes and its window keys.
    expect_parameters(LIT_SAMPLE_ID,
                      {"light_position", "light_ambient", "light_diffuse", "material_ambient",
                       "material_diffuse", "kc", "kl", "kq", "ambient_term", "diffuse_term",
                       "attenuation"},
                      {"1", "2", "A", "Left", "Right", "Up", "Down", "PageUp", "PageDown"});
}

TEST(AmbientDiffuse, SteeperFalloffFromAnotherPlace) {
    PointLight light = together::light();
    light.position = {-2.0f, 1.2f, -0.5f};
    light.kc = 0.2f;
    light.kl = 0.0f;
    light.kq = 0.2f;
    check("steep",
          set("light_position", light.position) + set("kc", light.kc) + set("kl", light.kl) +
              set("kq", light.kq),
          light, together::material());
}

TEST(AmbientDiffuse, OtherColoursWithoutAttenuation) {
    PointLight light = together::light();
    Material material = together::material();
    light.ambient = {0.3f, 0.25f, 0.4f};
    light.diffuse = {0.8f, 0.9f, 1.0f};
    material.ambient = {0.3f, 0.6f, 0.9f};
    material.diffuse = {0.9f, 0.7f, 0.3f};
    Terms terms;
    terms.attenuation = false;
    check("colours-unattenuated",
          set("light_ambient", light.ambient) + set("light_diffuse", light.diffuse) +
              set("material_ambient", material.ambient) +
              set("material_diffuse", material.diffuse) + set("attenuation", false),
          light, material, terms);
}

TEST(AmbientDiffuse, EachTermOff) {
    // Without the ambient term, black past the terminator; without the diffuse one, the ambient
    // colour everywhere.
    Terms terms;
    terms.ambient = false;
    check("no-ambient", set("ambient_term", false), together::light(), together::material(), terms);
    terms = {};
    terms.diffuse = false;
    check("no-diffuse", set("diffuse_term", false), together::light(), together::material(), terms);
}
