// 19_programmable_lighting: on a coarse sphere the per-pixel panel is the oracle's equation per
// pixel, the per-vertex panel is the oracle's per-vertex (Gouraud) evaluation and is furthest
// from the per-pixel truth at the highlight; the right panel is the toon or the half-Lambert
// equation as written here from their definitions.
#include "harness.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>
#include <set>

using namespace lit;
using namespace lit::test;

namespace {

const std::string kSize = "600x200"; // three 200x200 panels

const MeshData& sphere() {
    static const MeshData mesh = programmable::sphere();
    return mesh;
}

oracle::Expected expect_panel(const img::Image& frame, uint32_t panel, oracle::Shading shading,
                              const oracle::Shader& shader) {
    return oracle::expect(programmable::camera(), column(frame, panel, programmable::kPanels),
                          frame.width, frame.height, {{&sphere(), glm::mat4(1), shading}}, shader);
}

// Cel shading from its definition: the diffuse cosine rounded up to 1/bands steps, and a
// highlight that is all or nothing (on where Blinn-Phong's factor exceeds one half); both
// attenuated as the lecture's diffuse and specular terms are.
oracle::Shader toon(const oracle::Light& l, const oracle::Material& m, glm::vec3 eye, int bands) {
    return [=](const oracle::Surface& s) {
        const glm::vec3 L = oracle::to_light(l, s), V = glm::normalize(eye - s.position);
        const float NL = std::max(glm::dot(s.normal, L), 0.0f);
        const float level = std::ceil(NL * float(bands)) / float(bands);
        const float hn = std::max(glm::dot(glm::normalize(L + V), s.normal), 0.0f);
        const float spec = NL > 0 && std::pow(hn, m.shininess) > 0.5f ? 1.0f : 0.0f;
        return l.ambient * m.ambient +
               oracle::attenuation(l, oracle::light_distance(l, s)) *
                   (level * l.diffuse * m.diffuse + spec * l.specular * m.specular);
    };
}

// Half-Lambert: (L.N / 2 + 1/2)^2 in place of max(L.N, 0); the specular term and the
// attenuation unchanged.
oracle::Shader half_lambert(const oracle::Light& l, const oracle::Material& m, glm::vec3 eye) {
    return [=](const oracle::Surface& s) {
        const float wrap = glm::dot(s.normal, oracle::to_light(l, s)) * 0.5f + 0.5f;
        return l.ambient * m.ambient +
               oracle::attenuation(l, oracle::light_distance(l, s)) *
                   (wrap * wrap * l.diffuse * m.diffuse + oracle::specular_term(l, m, s, eye));
    };
}

img::Image render_case(const std::string& tag, const std::vector<std::string>& args) {
    return render(LIT_SAMPLE_ID, tag, args, kSize);
}

} // namespace

TEST(ProgrammableLighting, PerPixelMatchesWherePerVertexCannot) {
    const img::Image frame = render_case("default", {});
    ASSERT_FALSE(frame.empty());
    const OrbitCamera camera = programmable::camera();
    const oracle::Light light = to_oracle(lighting::light());
    const oracle::Material material = to_oracle(lighting::material());
    const oracle::Shader equation = oracle::equation(light, material, {}, camera.eye());
    const std::filesystem::path artifacts = artifact_dir(LIT_SAMPLE_ID);

    // The middle panel: the equation per pixel, as the oracle evaluates it on the same mesh.
    oracle::expect_agreement(
        frame, expect_panel(frame, programmable::PerPixel, oracle::Shading::PerPixel, equation),
        "per-pixel", artifacts);
    // The left panel: exactly the oracle's per-vertex evaluation...
    oracle::expect_agreement(
        frame, expect_panel(frame, programmable::PerVertex, oracle::Shading::PerVertex, equation),
        "per-vertex", artifacts);
    // ...and furthest from the per-pixel truth around the highlight (N = H on the sphere).
    const oracle::Expected truth =
        expect_panel(frame, programmable::PerVertex, oracle::Shading::PerPixel, equation);
    const glm::vec2 peak = oracle::project(
        camera, column(frame, programmable::PerVertex, programmable::kPanels),
        oracle::highlight_point({0, 0, 0}, 1.0f, lighting::light().position, camera.eye()));
    const float radius = 20.0f; // pixels: a tenth of the panel
    double near_sum = 0, far_sum = 0;
    size_t near_n = 0, far_n = 0;
    int worst = -1;
    glm::vec2 worst_at(0);
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const oracle::Pixel& p = truth.at(x, y);
            if (p.object < 0 || !p.interior)
                continue;
            const img::Rgba got = frame.at(x, y), want = to_rgba8(p.color);
            const int e = std::max(
                {std::abs(got.r - want.r), std::abs(got.g - want.g), std::abs(got.b - want.b)});
            const glm::vec2 at(x + 0.5f, y + 0.5f);
            if (e > worst)
                worst = e, worst_at = at;
            if (glm::distance(at, peak) < radius)
                near_sum += e, ++near_n;
            else
                far_sum += e, ++far_n;
        }
    ASSERT_GT(near_n, 100u);
    ASSERT_GT(far_n, 1000u);
    const double near_mean = near_sum / double(near_n), far_mean = far_sum / double(far_n);
    std::printf("[highlight] per-vertex vs per-pixel: mean error %.2f/255 within %.0f px of N = H"
                ", %.2f/255 elsewhere; worst %d/255 at (%.1f, %.1f), N = H at (%.1f, %.1f)\n",
                near_mean, radius, far_mean, worst, worst_at.x, worst_at.y, peak.x, peak.y);
    EXPECT_GT(near_mean, 4.0 * far_mean) << "per-vertex lighting should fail most at the highlight";
    EXPECT_GT(worst, 40) << "the highlight should be lost between the vertices";
    EXPECT_LT(glm::distance(worst_at, peak), radius) << "the largest error should be there";

    // The right panel, by default: the toon equation, and only its few levels.
    const oracle::Expected cel =
        expect_panel(frame, programmable::Custom, oracle::Shading::PerPixel,
                     toon(light, material, camera.eye(), programmable::kBands));
    oracle::expect_agreement(frame, cel, "toon", artifacts);
    std::set<img::Rgba> levels;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x)
            if (cel.at(x, y).object >= 0 && cel.at(x, y).interior)
                levels.insert(frame.at(x, y));
    // ambient alone, ambient + each diffuse band, with or without the highlight (one of the
    // diffuse levels at most carries it), and a few mixed pixels at the steps
    EXPECT_LE(levels.size(), size_t(programmable::kBands + 4)) << "toon shading has few colours";

    expect_parameters(LIT_SAMPLE_ID,
                      {"light_position", "light_ambient", "light_diffuse", "light_specular",
                       "material_ambient", "material_diffuse", "material_specular", "shininess",
                       "kc", "kl", "kq", "equation", "bands"},
                      {"E", "T", "Left", "Right", "Up", "Down", "PageUp", "PageDown"});
}

TEST(ProgrammableLighting, HalfLambertWrapsPastTheTerminator) {
    PointLight l = lighting::light();
    l.position = {3.5f, 0.5f, -2.0f}; // side on: half the visible side faces away
    l.kl = 0.1f, l.kq = 0.02f;        // and attenuated, as the lecture's terms are
    const img::Image frame =
        render_case("half-lambert", set("equation", 1.0f) + set("light_position", l.position) +
                                        set("kl", l.kl) + set("kq", l.kq));
    ASSERT_FALSE(frame.empty());
    const OrbitCamera camera = programmable::camera();
    const oracle::Light light = to_oracle(l);
    const oracle::Material material = to_oracle(lighting::material());
    const oracle::Expected wrap =
        expect_panel(frame, programmable::Custom, oracle::Shading::PerPixel,
                     half_lambert(light, material, camera.eye()));
    oracle::expect_agreement(frame, wrap, "half-lambert", artifact_dir(LIT_SAMPLE_ID));
    // Past the terminator the lecture's equation leaves ambient only; half-Lambert does not.
    const img::Rgba ambient = to_rgba8(oracle::ambient_term(light, material));
    size_t dark = 0, brighter = 0;
    for (auto [x, y] : past_terminator(wrap, light)) {
        ++dark;
        const img::Rgba c = frame.at(x, y);
        if (c.r > ambient.r + 3)
            ++brighter;
    }
    EXPECT_GT(dark, 2000u) << "the case should show much of the unlit side";
    EXPECT_GT(brighter, dark / 2) << "wrap lighting should reach past the terminator";
}

TEST(ProgrammableLighting, SharpHighlightWithAttenuation) {
    PointLight l = lighting::light();
    Material m = lighting::material();
    l.kc = 0.5f, l.kl = 0.3f, l.kq = 0.03f;
    l.diffuse = {0.9f, 1.0f, 0.8f};
    l.specular = glm::vec3(0.6f); // dim enough that the attenuated highlight does not saturate
    l.ambient = {0.3f, 0.2f, 0.1f};
    m.ambient = {0.2f, 0.5f, 0.9f}; // unlike the diffuse material, as the equations keep them
    m.shininess = 128.0f;
    const img::Image frame = render_case(
        "sharp", set("kc", l.kc) + set("kl", l.kl) + set("kq", l.kq) +
                     set("light_ambient", l.ambient) + set("light_diffuse", l.diffuse) +
                     set("light_specular", l.specular) + set("material_ambient", m.ambient) +
                     set("shininess", m.shininess));
    ASSERT_FALSE(frame.empty());
    const OrbitCamera camera = programmable::camera();
    const oracle::Shader equation = oracle::equation(to_oracle(l), to_oracle(m), {}, camera.eye());
    const std::filesystem::path artifacts = artifact_dir(LIT_SAMPLE_ID);
    oracle::expect_agreement(
        frame, expect_panel(frame, programmable::PerPixel, oracle::Shading::PerPixel, equation),
        "sharp-per-pixel", artifacts);
    oracle::expect_agreement(
        frame, expect_panel(frame, programmable::PerVertex, oracle::Shading::PerVertex, equation),
        "sharp-per-vertex", artifacts);
    oracle::expect_agreement(
        frame,
        expect_panel(frame, programmable::Custom, oracle::Shading::PerPixel,
                     toon(to_oracle(l), to_oracle(m), camera.eye(), programmable::kBands)),
        "sharp-toon", artifacts);
}

// Past the terminator the toon highlight is off, as the lecture's specular term is, even where
// H.N is large: the light side on and a low exponent put such pixels in view.
TEST(ProgrammableLighting, ToonHighlightStopsAtTheTerminator) {
    PointLight l = lighting::light();
    Material m = lighting::material();
    l.position = {3.5f, 0.5f, -2.0f};
    m.shininess = 2.0f;
    const img::Image frame = render_case("toon-terminator", set("light_position", l.position) +
                                                                set("shininess", m.shininess));
    ASSERT_FALSE(frame.empty());
    const OrbitCamera camera = programmable::camera();
    const oracle::Light light = to_oracle(l);
    const oracle::Expected expected =
        expect_panel(frame, programmable::Custom, oracle::Shading::PerPixel,
                     toon(light, to_oracle(m), camera.eye(), programmable::kBands));
    oracle::expect_agreement(frame, expected, "toon-terminator", artifact_dir(LIT_SAMPLE_ID));
    size_t would_glow = 0; // past the terminator, where the all-or-nothing test alone says on
    for (auto [x, y] : past_terminator(expected, light)) {
        const oracle::Surface& p = expected.at(x, y).surface;
        const glm::vec3 L = oracle::to_light(light, p),
                        V = glm::normalize(camera.eye() - p.position);
        would_glow +=
            std::pow(std::max(glm::dot(glm::normalize(L + V), p.normal), 0.0f), m.shininess) > 0.5f;
    }
    EXPECT_GT(would_glow, 200u) << "the case must have H.N large past the terminator";
}
