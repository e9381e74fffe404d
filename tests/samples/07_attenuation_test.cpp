// 07_attenuation: the floor shows attenuation(d) x diffuse_light x diffuse_material as the
// oracle evaluates it, and brightness ratios between points of the floor follow
// 1 / (kc + kl d + kq d^2) within 1%.
#include "harness.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <algorithm>
#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;

namespace {

int brightness(img::Rgba c) {
    return c.r + c.g + c.b;
}

// The light's diffuse colour as it arrives at each floor point, at distance d: the factor
// alone, no angle.
oracle::Expected expect_arriving(const img::Image& frame, const oracle::Light& light,
                                 const Material& m) {
    const MeshData floor = floor_light::floor();
    const oracle::Shader arriving = [&](const oracle::Surface& s) {
        return oracle::attenuation(light, oracle::light_distance(light, s)) * light.diffuse *
               m.diffuse;
    };
    return oracle::expect(floor_light::camera(), full_frame(frame), frame.width, frame.height,
                          {{&floor}}, arriving);
}

void check(const std::string& tag, const std::vector<std::string>& args, const PointLight& l,
           const Material& m) {
    const img::Image frame = render(LIT_SAMPLE_ID, tag, args);
    ASSERT_FALSE(frame.empty());
    const oracle::Light light = to_oracle(l);
    const oracle::Expected expected = expect_arriving(frame, light, m);
    oracle::expect_agreement(frame, expected, tag, artifact_dir(LIT_SAMPLE_ID));

    // Probes: floor pixels bright enough that 8-bit rounding stays well under 1% of a ratio,
    // and not clamped. The one nearest the light is the reference.
    struct Probe {
        int x, y;
        float d;
    };
    std::vector<Probe> probes;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const oracle::Pixel& p = expected.at(x, y);
            const glm::vec3 c = p.color;
            if (p.object >= 0 && p.interior && c.r + c.g + c.b >= 0.45f * 3 &&
                std::max({c.r, c.g, c.b}) <= 0.98f)
                probes.push_back({x, y, oracle::light_distance(light, p.surface)});
        }
    ASSERT_GT(probes.size(), 20u) << tag << ": too few bright floor pixels";
    std::sort(probes.begin(), probes.end(), [](auto& a, auto& b) { return a.d < b.d; });
    const Probe ref = probes.front();
    const double ref_brightness = brightness(frame.at(ref.x, ref.y));
    const float ref_factor = oracle::attenuation(light, ref.d);
    double smallest_ratio = 1, worst = 0;
    float farthest = ref.d;
    for (int i = 1; i <= 8; ++i) {
        const Probe p = probes[i * (probes.size() - 1) / 8];
        const double want = oracle::attenuation(light, p.d) / ref_factor;
        const double got = brightness(frame.at(p.x, p.y)) / ref_brightness;
        smallest_ratio = std::min(smallest_ratio, want);
        worst = std::max(worst, std::abs(got / want - 1));
        farthest = std::max(farthest, p.d);
        EXPECT_NEAR(got / want, 1.0, 0.01)
            << tag << ": pixel (" << p.x << ", " << p.y << ") at d = " << p.d << " vs (" << ref.x
            << ", " << ref.y << ") at d = " << ref.d << ": brightness ratio " << got
            << ", 1/(kc + kl d + kq d^2) ratio " << want;
    }
    std::printf("[ratios] %s: 8 probes, d from %.2f to %.2f, factor ratio down to %.3f, worst "
                "deviation %.2f%%\n",
                tag.c_str(), ref.d, farthest, smallest_ratio, 100 * worst);
    // The probes must span a real falloff, or any constant would pass.
    EXPECT_LT(smallest_ratio, 0.75) << tag << ": probes too close in brightness";
}

} // namespace

TEST(Attenuation, DefaultFrameAndHelp) {
    check("default", {}, floor_light::light(), floor_light::material());
    // --help lists the lecture quantities the sample takes and its window keys.
    expect_parameters(
        LIT_SAMPLE_ID,
        {"light_position", "light_diffuse", "material_diffuse", "kc", "kl", "kq", "attenuation"},
        {"A", "Left", "Right", "Up", "Down", "PageUp", "PageDown"});
}

// Switched off, the factor is 1: the floor is one colour, near the light and far from it.
TEST(Attenuation, SwitchedOffTheFactorIsOne) {
    const img::Image frame = render(LIT_SAMPLE_ID, "off", set("attenuation", false));
    ASSERT_FALSE(frame.empty());
    oracle::expect_agreement(
        frame,
        expect_arriving(frame, to_oracle(floor_light::light(), {.attenuation = false}),
                        floor_light::material()),
        "off", artifact_dir(LIT_SAMPLE_ID));
}

TEST(Attenuation, LinearOnlyWithTheLightElsewhere) {
    PointLight light = floor_light::light();
    light.position = {1.5f, 0.8f, -1.0f};
    light.kc = 0.6f;
    light.kl = 0.5f;
    light.kq = 0.0f;
    check("linear",
          set("light_position", light.position) + set("kc", light.kc) + set("kl", light.kl) +
              set("kq", light.kq),
          light, floor_light::material());
}

TEST(Attenuation, QuadraticOnlyInOtherColours) {
    PointLight light = floor_light::light();
    Material material = floor_light::material();
    light.kc = 0.3f;
    light.kl = 0.0f;
    light.kq = 0.3f;
    light.diffuse = {0.7f, 0.9f, 1.0f};
    material.diffuse = {0.8f, 0.8f, 0.9f};
    check("quadratic",
          set("kc", light.kc) + set("kl", light.kl) + set("kq", light.kq) +
              set("light_diffuse", light.diffuse) + set("material_diffuse", material.diffuse),
          light, material);
}

TEST(Attenuation, BadQuantitiesAreUsageErrors) {
    // Each sample takes exactly the quantities of its equation: 07 has no highlight. A bad value
    // names the parameter and the value.
    for (const auto& [assignment, named] :
         {std::pair<std::string, std::string>{"shininess=8", "unknown parameter 'shininess'"},
          {"kq=-1", "kq=-1"}}) {
        const RunResult r = run(LIT_SAMPLE_ID, {"--headless", "--set", assignment});
        EXPECT_EQ(r.exit_code, 2) << assignment;
        EXPECT_NE(r.err.substr(0, r.err.find('\n')).find(named), std::string::npos) << r.err;
    }
}
