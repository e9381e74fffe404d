// 09_specular: every pixel is the Blinn-Phong term as the oracle evaluates it; the brightest
// pixel is where N = H, found analytically on the sphere; and past the terminator there is no
// highlight, even where H.N > 0.
#include "harness.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;

namespace {

void check(const std::string& tag, const std::vector<std::string>& args, const PointLight& l,
           const Material& m) {
    const img::Image frame = render(LIT_SAMPLE_ID, tag, args);
    ASSERT_FALSE(frame.empty());
    const MeshData sphere = lighting::sphere();
    const OrbitCamera camera = lighting::camera();
    const oracle::Light light = to_oracle(l);
    const oracle::Material material = to_oracle(m);
    const oracle::Expected expected =
        oracle::expect(camera, full_frame(frame), frame.width, frame.height, {{&sphere}},
                       oracle::equation(light, material, {false, false, true}, camera.eye()));
    oracle::expect_agreement(frame, expected, tag, artifact_dir(LIT_SAMPLE_ID));

    // The brightest pixels lie where the normal is the half vector.
    const img::Brightest top = img::brightest(frame);
    const glm::vec3 peak = oracle::highlight_point({0, 0, 0}, 1.0f, l.position, camera.eye());
    ASSERT_GT(glm::dot(peak, camera.eye() - peak), 0.0f) << tag << ": N = H must face the eye";
    const glm::vec2 want = oracle::project(camera, full_frame(frame), peak);
    EXPECT_LT(glm::length(glm::vec2(top.x, top.y) - want), 1.5f)
        << tag << ": brightest pixel at " << top.x << ", " << top.y << "; N = H projects to "
        << want.x << ", " << want.y;
    EXPECT_GT(top.value, 150) << tag << ": the highlight should be bright";

    // Past the terminator: exactly nothing.
    const auto dark = past_terminator(expected, light);
    size_t lit_there = 0;
    for (auto [x, y] : dark) {
        const img::Rgba c = frame.at(x, y);
        if ((c.r || c.g || c.b) && ++lit_there <= 5)
            ADD_FAILURE() << tag << ": pixel (" << x << ", " << y << ") with L.N <= 0 is "
                          << img::to_string(c) << ", should have no specular light";
    }
    EXPECT_EQ(lit_there, 0u) << "of " << dark.size() << " pixels past the terminator";
    EXPECT_GT(dark.size(), 150u) << tag << ": the view should show the unlit side";
}

} // namespace

TEST(Specular, DefaultFrameAndHelp) {
    check("default", {}, lighting::light(), lighting::material());
    // --help lists the lecture quantities the sample takes and its window keys.
    expect_parameters(
        LIT_SAMPLE_ID,
        {"light_position", "light_specular", "material_specular", "shininess", "specular_term"},
        {"3", "Left", "Right", "Up", "Down", "PageUp", "PageDown"});
}

TEST(Specular, LightBehindWithABroadHighlight) {
    // Light and eye far apart, and a low exponent: past the terminator H.N is still large
    // there, so only the L.N <= 0 rule keeps the unlit side dark.
    PointLight light = lighting::light();
    Material material = lighting::material();
    light.position = {3.5f, 0.5f, -2.0f};
    material.shininess = 3.0f;
    const OrbitCamera camera = lighting::camera();
    const oracle::Light o = to_oracle(light);
    size_t would_glow = 0;
    for (int i = 0; i < 2000; ++i) { // points of the sphere facing the eye, away from the light
        const float u = float(i % 50) / 50 * 6.2832f, v = float(i / 50) / 40 * 3.1416f;
        const glm::vec3 n{std::sin(v) * std::cos(u), std::cos(v), std::sin(v) * std::sin(u)};
        const glm::vec3 L = glm::normalize(o.position - n), V = glm::normalize(camera.eye() - n);
        if (glm::dot(L, n) < 0 && glm::dot(V, n) > 0 &&
            std::pow(std::max(glm::dot(glm::normalize(L + V), n), 0.0f), material.shininess) *
                    material.specular.r >
                4.0f / 255)
            ++would_glow;
    }
    ASSERT_GT(would_glow, 50u) << "the case must have H.N > 0 past the terminator";
    check("behind-broad",
          set("light_position", light.position) + set("shininess", material.shininess), light,
          material);
}

TEST(Specular, SharpHighlightInColour) {
    PointLight light = lighting::light();
    Material material = lighting::material();
    light.position = {-2.0f, 3.0f, 2.5f};
    light.specular = {1.0f, 0.8f, 0.6f};
    material.specular = {0.7f, 0.9f, 1.0f};
    material.shininess = 128.0f;
    check("sharp-colour",
          set("light_position", light.position) + set("light_specular", light.specular) +
              set("material_specular", material.specular) + set("shininess", material.shininess),
          light, material);
}

TEST(Specular, TermSwitchedOffLeavesTheSphereBlack) {
    const img::Image frame = render(LIT_SAMPLE_ID, "off", set("specular_term", false));
    ASSERT_FALSE(frame.empty());
    const MeshData sphere = lighting::sphere();
    const OrbitCamera camera = lighting::camera();
    const oracle::Expected expected = oracle::expect(
        camera, full_frame(frame), frame.width, frame.height, {{&sphere}},
        oracle::equation(to_oracle(lighting::light()), to_oracle(lighting::material()),
                         {false, false, false}, camera.eye()));
    oracle::expect_agreement(frame, expected, "off", artifact_dir(LIT_SAMPLE_ID));
}
