// 11_flat_smooth_lighting: the flat panel is one colour per polygon, the equation at its
// provoking vertex with the face normal; the smooth panel is the equation at the vertices,
// interpolated (Gouraud), and measurably not the equation per pixel.
#include "harness.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>
#include <set>

using namespace lit;
using namespace lit::test;

namespace {

const std::string kSize = "240x120"; // two 120x120 panels

void check(const std::string& tag, const std::vector<std::string>& args, const PointLight& l,
           const Material& m, const Terms& terms = {}) {
    const img::Image frame = render(LIT_SAMPLE_ID, tag, args, kSize);
    ASSERT_FALSE(frame.empty());
    const MeshData faceted = flat_smooth::faceted_sphere(), smooth = flat_smooth::smooth_sphere();
    const OrbitCamera camera = flat_smooth::camera();
    const oracle::Shader shader =
        oracle::equation(to_oracle(l, terms), to_oracle(m), to_oracle(terms), camera.eye());
    const auto panel = [&](uint32_t i) { return column(frame, i, flat_smooth::kPanels); };

    // Left: per polygon.
    const oracle::Expected flat =
        oracle::expect(camera, panel(0), frame.width, frame.height,
                       {{&faceted, glm::mat4(1), oracle::Shading::Flat}}, shader);
    oracle::expect_agreement(frame, flat, tag + "-flat", artifact_dir(LIT_SAMPLE_ID));
    std::map<int, std::set<img::Rgba>> colours; // per triangle, over its interior pixels
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x)
            if (flat.at(x, y).object >= 0 && flat.at(x, y).interior)
                colours[flat.at(x, y).triangle].insert(frame.at(x, y));
    EXPECT_GT(colours.size(), 40u) << tag << ": visible polygons";
    for (const auto& [triangle, set] : colours)
        EXPECT_EQ(set.size(), 1u) << tag << ": triangle " << triangle << " has " << set.size()
                                  << " colours; lit per polygon it has one";

    // Right: per vertex. And per-pixel lighting of the same mesh would be far off, so the
    // agreement above is Gouraud's and no other.
    const oracle::Expected gouraud =
        oracle::expect(camera, panel(1), frame.width, frame.height,
                       {{&smooth, glm::mat4(1), oracle::Shading::PerVertex}}, shader);
    oracle::expect_agreement(frame, gouraud, tag + "-smooth", artifact_dir(LIT_SAMPLE_ID));
    const oracle::Expected per_pixel =
        oracle::expect(camera, panel(1), frame.width, frame.height, {{&smooth}}, shader);
    const oracle::Agreement other = oracle::compare(frame, per_pixel, 2);
    std::printf("[per-pixel] %s-smooth: %s\n", tag.c_str(), other.describe().c_str());
    EXPECT_LT(other.fraction_within(), 0.9)
        << tag << ": the smooth panel also matches per-pixel lighting: " << other.describe();
}

} // namespace

TEST(FlatSmoothLighting, DefaultFrameAndHelp) {
    check("default", {}, lighting::light(), lighting::material());
    // --help lists the lecture quantities the sample takes and its window keys.
    expect_parameters(LIT_SAMPLE_ID,
                      {"light_position", "light_ambient", "light_diffuse", "light_specular",
                       "material_ambient", "material_diffuse", "material_specular", "shininess",
                       "kc", "kl", "kq", "ambient_term", "diffuse_term", "specular_term",
                       "attenuation"},
                      {"1", "2", "3", "A", "Left", "Right", "Up", "Down", "PageUp", "PageDown"});
}

TEST(FlatSmoothLighting, LightFromTheLeft) {
    PointLight light = lighting::light();
    light.position = {-3.0f, 1.5f, 2.0f};
    check("left", set("light_position", light.position), light, lighting::material());
}

TEST(FlatSmoothLighting, BroadHighlightAndAttenuation) {
    PointLight light = lighting::light();
    Material material = lighting::material();
    light.kc = 0.5f;
    light.kl = 0.1f;
    light.kq = 0.03f;
    material.shininess = 6.0f;
    material.diffuse = {0.4f, 0.7f, 0.3f};
    check("broad",
          set("kc", light.kc) + set("kl", light.kl) + set("kq", light.kq) +
              set("shininess", material.shininess) + set("material_diffuse", material.diffuse),
          light, material);
}

// Each switch, per polygon and per vertex alike; attenuation with a light that has some.
TEST(FlatSmoothLighting, TermsSwitchedOff) {
    for (const std::string term : {"ambient_term", "diffuse_term", "specular_term"})
        check("no-" + term, set(term, false), lighting::light(), lighting::material(),
              all_but(term));
    PointLight light = lighting::light();
    light.kl = 0.2f;
    light.kq = 0.05f;
    Terms unattenuated;
    unattenuated.attenuation = false;
    check("unattenuated", set("kl", light.kl) + set("kq", light.kq) + set("attenuation", false),
          light, lighting::material(), unattenuated);
}
