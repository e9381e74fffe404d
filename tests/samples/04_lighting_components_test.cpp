// 04_lighting_components: each of the first three panels is its term alone, as the oracle
// evaluates it, and the fourth is their sum, pixel by pixel.
#include "harness.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;

namespace {

const std::string kSize = "480x120"; // four 120x120 panels, so every panel has the same pixels

struct Case {
    std::string tag;
    std::vector<std::string> args;
    PointLight light = lighting::light();
    Material material = lighting::material();
    Terms terms;
};

void check(const Case& c) {
    const img::Image frame = render(LIT_SAMPLE_ID, c.tag, c.args, kSize);
    ASSERT_FALSE(frame.empty());
    const MeshData sphere = lighting::sphere();
    const OrbitCamera camera = lighting::camera();
    const oracle::Light light = to_oracle(c.light);
    const oracle::Material material = to_oracle(c.material);

    // Panels 0-2: the oracle with only that term switched on (and only if the sample has it on).
    const char* names[] = {"ambient", "diffuse", "specular", "sum"};
    for (int panel = 0; panel < 4; ++panel) {
        const bool all = panel == components::Sum;
        const oracle::Terms terms{c.terms.ambient && (all || panel == components::Ambient),
                                  c.terms.diffuse && (all || panel == components::Diffuse),
                                  c.terms.specular && (all || panel == components::Specular)};
        const oracle::Expected expected = oracle::expect(
            camera, column(frame, panel, components::kPanels), frame.width, frame.height,
            {{&sphere}}, oracle::equation(light, material, terms, camera.eye()));
        oracle::expect_agreement(frame, expected, c.tag + "-" + names[panel],
                                 artifact_dir(LIT_SAMPLE_ID));
    }

    // Panel 3 against the GPU's own panels 0-2: the sum of what they show, clamped as a UNORM
    // target clamps. Three roundings, so within 2/255.
    const int w = frame.width / 4;
    img::Image sum = frame;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < w; ++x) {
            const img::Rgba a = frame.at(x, y), d = frame.at(x + w, y), s = frame.at(x + 2 * w, y);
            auto add = [](int p, int q, int r) { return uint8_t(std::min(255, p + q + r)); };
            sum.at(x + 3 * w, y) = {add(a.r, d.r, s.r), add(a.g, d.g, s.g), add(a.b, d.b, s.b),
                                    255};
        }
    const oracle::Expected geometry =
        oracle::expect(camera, column(frame, 3, components::kPanels), frame.width, frame.height,
                       {{&sphere}}, [](const oracle::Surface&) { return glm::vec3(0); });
    const img::DiffReport r = img::diff(frame, sum, 2, geometry.interior_object());
    std::printf("[sum] %s: %s\n", c.tag.c_str(), r.describe().c_str());
    EXPECT_GT(r.compared, 2000u);
    EXPECT_LE(double(r.over_tolerance), 0.005 * double(r.compared))
        << c.tag << ": sum panel vs the sum of the three panels: " << r.describe();
}

} // namespace

TEST(LightingComponents, DefaultFrameAndHelp) {
    check({"default", {}});
    // --help lists the lecture quantities the sample takes and its window keys.
    expect_parameters(LIT_SAMPLE_ID,
                      {"light_position", "light_ambient", "light_diffuse", "light_specular",
                       "material_ambient", "material_diffuse", "material_specular", "shininess",
                       "ambient_term", "diffuse_term", "specular_term"},
                      {"1", "2", "3", "Left", "Right", "Up", "Down", "PageUp", "PageDown"});
}

TEST(LightingComponents, LightFromTheLeftAndABroaderHighlight) {
    Case c{"left-broad"};
    c.light.position = {-2.5f, 2.0f, 2.5f};
    c.material.shininess = 8.0f;
    c.args = set("light_position", c.light.position) + set("shininess", c.material.shininess);
    check(c);
}

TEST(LightingComponents, OtherColoursAndTheDiffuseTermOff) {
    Case c{"colours-no-diffuse"};
    c.light.ambient = {0.3f, 0.3f, 0.5f};
    c.light.specular = {1.0f, 0.9f, 0.6f};
    c.material.ambient = {0.2f, 0.5f, 0.9f};
    c.material.specular = {0.6f, 0.6f, 0.3f};
    c.terms.diffuse = false;
    c.args = set("light_ambient", c.light.ambient) + set("light_specular", c.light.specular) +
             set("material_ambient", c.material.ambient) +
             set("material_specular", c.material.specular) + set("diffuse_term", false);
    check(c);
}

TEST(LightingComponents, AmbientAndSpecularTermsOff) {
    // Their panels go black, and the sum is the diffuse term alone.
    Case c{"no-ambient-no-specular"};
    c.terms.ambient = false;
    c.terms.specular = false;
    c.args = set("ambient_term", false) + set("specular_term", false);
    check(c);
}
