// 14_baked_shadows: the floor is texel x lighting and the sphere the plain equation, for the
// light where the shadow was painted and for the light moved; moving it changes what is lit
// (the sphere's lit side, the floor's brightness), but the dark patch on the floor stays
// exactly where the shadow was painted, not where the sphere now blocks the light.
#include "harness.hpp"
#include "scene.hpp"
#include "texture_case.hpp"

#include <gtest/gtest.h>
#include <optional>

using namespace lit;
using namespace lit::test;

namespace {

constexpr int kFloor = 0, kSphere = 1;

// Does the sphere block the way from floor point `p` to the light at `light`?
bool blocked(glm::vec3 p, glm::vec3 light) {
    const glm::vec3 d = glm::normalize(light - p), oc = p - baked::kSphereCentre;
    const float b = glm::dot(oc, d);
    const float disc = b * b - (glm::dot(oc, oc) - baked::kSphereRadius * baked::kSphereRadius);
    return disc > 0 && -b - std::sqrt(disc) > 0;
}

glm::vec3 floor_point(glm::vec2 uv) {
    return {(2 * uv.x - 1) * baked::kFloorHalf, 0, (2 * uv.y - 1) * baked::kFloorHalf};
}

// Whether `light` shadows the floor at this pixel, or nullopt when the pixel's footprint (and
// the few texels mip filtering blends into it) reaches across the shadow's edge.
std::optional<bool> shadowed(const oracle::Surface& s, glm::vec3 light) {
    const float m = 2 * std::max({std::abs(s.duv_dx.x), std::abs(s.duv_dx.y), std::abs(s.duv_dy.x),
                                  std::abs(s.duv_dy.y)}) +
                    3.0f / 256;
    const bool centre = blocked(floor_point(s.uv), light);
    for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
            if (blocked(floor_point(s.uv + m * glm::vec2(i, j)), light) != centre)
                return std::nullopt;
    return centre;
}

struct Case {
    img::Image frame;
    oracle::Expected lit; // the equation without the texture
    glm::vec3 light;
};

Case check(const std::string& tag, const std::vector<std::string>& args, float degrees,
           const Terms& terms = {}) {
    Case c{render(LIT_SAMPLE_ID, tag, args), {}, baked_shadows::light_position(degrees, 0, 0)};
    EXPECT_FALSE(c.frame.empty());
    if (c.frame.empty())
        return c;
    const MeshData floor = baked_shadows::floor(), sphere = baked_shadows::sphere();
    PointLight light = baked_shadows::light();
    light.position = c.light;
    const OrbitCamera camera = baked_shadows::camera();
    c.lit = oracle::expect(camera, full_frame(c.frame), c.frame.width, c.frame.height,
                           {{&floor}, {&sphere, baked_shadows::sphere_model()}},
                           oracle::equation(to_oracle(light), to_oracle(baked_shadows::material()),
                                            to_oracle(terms), camera.eye()));

    // The floor: texel x lighting.
    const oracle::CpuTexture texture(
        read_image(std::filesystem::path(LIT_SOURCE_ASSET_DIR) / baked_shadows::kFloorTexture),
        true, false);
    const TextureCheck floor_check = check_textured(c.frame, c.lit, texture, kFloor, 0.5f);
    std::printf("[floor] %s: %s\n", tag.c_str(), describe(floor_check).c_str());
    EXPECT_GE(floor_check.fraction_within(), 0.995) << tag << ": " << describe(floor_check);
    EXPECT_GT(floor_check.compared, 4000u) << tag;

    // The sphere: the equation, untextured.
    oracle::Expected sphere_only = c.lit;
    for (oracle::Pixel& p : sphere_only.pixels)
        if (p.object != kSphere)
            p.object = -1;
    oracle::expect_agreement(c.frame, sphere_only, tag + "-sphere", artifact_dir(LIT_SAMPLE_ID));
    expect_exact_agreement(c.frame, sphere_only, tag + "-sphere");
    return c;
}

// Of the floor pixels clear of any shadow edge: how many the frame shows dark (texel below
// what any unshadowed floor texel is, even a plank gap), and of those, how many disagree with
// the painted shadow, and how many with the shadow the light at `light` would cast.
struct Dark {
    size_t pixels = 0, painted = 0, wrong_for_painted = 0, wrong_for_light = 0;
};

Dark dark_patch(const Case& c) {
    // Unshadowed floor texels are at least 0.55 x 0.93 x 0.6 = 0.31 in red (a plank gap),
    // shadowed ones at most 0.70 x kShadowFactor = 0.245 (assets/generate.cpp).
    const float threshold = 0.28f;
    Dark d;
    for (int y = 0; y < c.lit.height; ++y)
        for (int x = 0; x < c.lit.width; ++x) {
            const oracle::Pixel& p = c.lit.at(x, y);
            if (p.object != kFloor || !p.interior)
                continue;
            const auto painted = shadowed(p.surface, baked::kLight);
            const auto now = shadowed(p.surface, c.light);
            if (!painted || !now)
                continue;
            const bool dark = c.frame.at(x, y).r / 255.0f < threshold * p.color.r;
            ++d.pixels;
            d.painted += *painted;
            d.wrong_for_painted += dark != *painted;
            d.wrong_for_light += dark != *now;
        }
    return d;
}

} // namespace

TEST(BakedShadows, PaintedShadowIsRightAtItsLightAndHelp) {
    const Case c = check("painted", {}, 0.0f);
    const Dark d = dark_patch(c);
    std::printf("painted light: %zu of %zu floor pixels in the painted shadow, %zu differ\n",
                d.painted, d.pixels, d.wrong_for_painted);
    EXPECT_GT(d.painted, 150u) << "the painted shadow should be in view";
    EXPECT_LE(d.wrong_for_painted, d.pixels / 200);
    expect_parameters(LIT_SAMPLE_ID, {"light_angle", "light_speed", "ambient_term", "diffuse_term"},
                      {"1", "2"});
}

// Floor and sphere alike, each term switched off.
TEST(BakedShadows, TermsSwitchedOff) {
    check("no-ambient", set("ambient_term", false), 0.0f, {.ambient = false});
    check("no-diffuse", set("diffuse_term", false), 0.0f, {.diffuse = false});
}

TEST(BakedShadows, MovingTheLightMovesTheLightingButNotTheShadow) {
    const Case at = check("angle-0", {"--set", "light_speed=0"}, 0.0f);
    for (float degrees : {90.0f, 180.0f}) {
        const std::string tag = "angle-" + std::to_string(int(degrees));
        const Case moved =
            check(tag, set("light_angle", degrees) + set("light_speed", 0.0f), degrees);
        if (moved.frame.empty() || at.frame.empty())
            continue;
        const Dark d = dark_patch(moved);
        std::printf("%s: dark patch vs painted shadow: %zu of %zu differ; vs the shadow this "
                    "light casts: %zu differ\n",
                    tag.c_str(), d.wrong_for_painted, d.pixels, d.wrong_for_light);
        EXPECT_LE(d.wrong_for_painted, d.pixels / 200) << tag << ": the dark patch moved";
        EXPECT_GT(d.wrong_for_light, 150u)
            << tag << ": the light must move the true shadow well away from the painted one";

        // What is lit changes: sphere pixels facing the light in one frame and not the other,
        // and the frames differ there.
        size_t sphere = 0, turned = 0, brighter = 0;
        for (int y = 0; y < moved.lit.height; ++y)
            for (int x = 0; x < moved.lit.width; ++x) {
                const oracle::Pixel &p = at.lit.at(x, y), &q = moved.lit.at(x, y);
                if (p.object != kSphere || !p.interior)
                    continue;
                ++sphere;
                const float before =
                    glm::dot(glm::normalize(at.light - p.surface.position), p.surface.normal);
                const float after =
                    glm::dot(glm::normalize(moved.light - q.surface.position), q.surface.normal);
                if (before <= 0 && after > 0.3f) {
                    ++turned;
                    brighter += moved.frame.at(x, y).r > at.frame.at(x, y).r + 40;
                }
            }
        EXPECT_GT(turned, sphere / 20) << tag << ": the sphere's lit side should move";
        EXPECT_GE(brighter, turned * 99 / 100) << tag;
    }
}

TEST(BakedShadows, TheLightCirclesWithTime) {
    // 3 s at 30 degrees per second: the frame of light_angle=90.
    const img::Image timed = render(LIT_SAMPLE_ID, "time-3", {"--time", "3"});
    const img::Image placed =
        render(LIT_SAMPLE_ID, "placed-90", set("light_angle", 90.0f) + set("light_speed", 0.0f));
    ASSERT_FALSE(timed.empty() || placed.empty());
    const img::Image still = render(LIT_SAMPLE_ID, "time-0", {});
    size_t same = 0, moved = 0;
    for (size_t i = 0; i < timed.pixels.size(); ++i) {
        const img::Rgba a = timed.pixels[i], b = placed.pixels[i], c = still.pixels[i];
        same += std::abs(a.r - b.r) <= 1 && std::abs(a.g - b.g) <= 1 && std::abs(a.b - b.b) <= 1;
        moved += a != c;
    }
    EXPECT_GE(same, timed.pixels.size() * 999 / 1000);
    EXPECT_GT(moved, timed.pixels.size() / 10) << "the light should have moved by t = 3 s";
}
