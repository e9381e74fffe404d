// 20_shadow_mapping: pixels a CPU ray towards the light finds blocked are ambient-only, pixels it
// finds unblocked are the lecture's equation (both away from a narrow band at shadow edges);
// with no depth bias the lit floor is full of false shadow (acne), from the plane's bound on the
// floor has none, and at the default bias no object has any; far too much bias lets light under
// the cube (peter-panning).
#include "harness.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;

namespace {

const std::string kSize = "240x180";
constexpr int kBand = 2; // pixels either side of a shadow edge left out of exact comparisons

enum State : int8_t { None = -1, Lit = 0, Occluded = 1 };

// The oracle's view of one frame, with each surface pixel classified by a shadow ray.
struct Shadowed {
    oracle::Expected expected;  // the equation where lit, ambient-only where occluded; band
                                // and silhouette pixels are not interior
    std::vector<State> state;   // per pixel
    std::vector<bool> compared; // interior and away from every shadow edge
};

// The scene's triangles in world space, as raycast's intersect() places them, and a sphere
// around each object's: a shadow ray that misses the sphere skips the object's triangles.
struct Occluder {
    std::vector<std::array<glm::vec3, 3>> triangles;
    glm::vec3 centre{0.0f};
    float radius = 0;
};

std::vector<Occluder> occluders(const std::vector<shadows::Object>& objects) {
    std::vector<Occluder> out;
    for (const shadows::Object& o : objects) {
        Occluder& occluder = out.emplace_back();
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (uint32_t t = 0; t < o.mesh.indices.size() / 3; ++t) {
            std::array<glm::vec3, 3>& v = occluder.triangles.emplace_back();
            const auto c = corners(o.mesh, t);
            for (int i = 0; i < 3; ++i) {
                v[size_t(i)] = o.model * glm::vec4(o.mesh.vertices[c[size_t(i)]].position, 1);
                lo = glm::min(lo, v[size_t(i)]);
                hi = glm::max(hi, v[size_t(i)]);
            }
        }
        occluder.centre = (lo + hi) * 0.5f;
        occluder.radius = glm::distance(hi, lo) * 0.5f + 1e-3f;
    }
    return out;
}

// Where P lies in the light's view, the shadow map's frustum: the larger of |x| and |y| in its
// normalized device coordinates (up to 1 inside), or infinity behind the light or past its far
// plane. The sample's matrix, held to hand geometry by TheLightsFrustumIsWhatThePageSays.
float in_light_view(glm::vec3 light, glm::vec3 P) {
    const glm::vec4 clip = shadows::light_view_proj(light) * glm::vec4(P, 1.0f);
    if (clip.w <= 0.0f || clip.z > clip.w)
        return INFINITY;
    return std::max(std::abs(clip.x), std::abs(clip.y)) / clip.w;
}

// Blocked when the surface itself faces away from the light (its own shadow, which the depth
// pass records too: its other side is nearer the light), or when the segment from the point to
// the light crosses any object inside the light's frustum.
bool occluded(const std::vector<Occluder>& scene, const oracle::Pixel& p, glm::vec3 light) {
    const auto& v = scene[size_t(p.object)].triangles[size_t(p.triangle)];
    const glm::vec3 face = glm::normalize(glm::cross(v[1] - v[0], v[2] - v[0]));
    const glm::vec3 P = p.surface.position;
    if (glm::dot(face, light - P) <= 0.0f)
        return true;
    if (in_light_view(light, P) > 1.0f)
        return false; // the map holds nothing there, so nothing casts a shadow on it
    const Ray ray{P + face * 1e-3f, glm::normalize(light - P)};
    const float d = glm::distance(light, ray.origin);
    for (const Occluder& o : scene) {
        // Distance from the sphere's centre to the segment.
        const float along = std::clamp(glm::dot(o.centre - ray.origin, ray.direction), 0.0f, d);
        if (glm::distance(ray.origin + along * ray.direction, o.centre) > o.radius)
            continue;
        for (const auto& t : o.triangles)
            if (auto hit = intersect_triangle(ray, t[0], t[1], t[2]); hit && hit->distance < d)
                return true;
    }
    return false;
}

// The oracle's frame of the scene, lit everywhere: no shadows yet.
oracle::Expected expect_unshadowed(const img::Image& frame, const PointLight& l,
                                   const Material& m) {
    const std::vector<shadows::Object> objects = shadows::objects();
    std::vector<oracle::Object> placed;
    for (const shadows::Object& o : objects)
        placed.push_back({&o.mesh, o.model});
    const OrbitCamera camera = shadows::camera();
    return oracle::expect(camera, full_frame(frame), frame.width, frame.height, placed,
                          oracle::equation(to_oracle(l), to_oracle(m), {}, camera.eye()));
}

Shadowed classify(const img::Image& frame, const PointLight& l, const Material& m) {
    const std::vector<shadows::Object> objects = shadows::objects();
    const oracle::Light light = to_oracle(l);
    const oracle::Material material = to_oracle(m);
    Shadowed s{expect_unshadowed(frame, l, m), {}, {}};
    const int w = frame.width, h = frame.height;
    const std::vector<Occluder> scene = occluders(objects);
    s.state.assign(size_t(w * h), None);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (const oracle::Pixel& p = s.expected.at(x, y); p.object >= 0)
                s.state[size_t(y * w + x)] = occluded(scene, p, l.position) ? Occluded : Lit;
    s.compared.assign(size_t(w * h), false);
    const glm::vec3 ambient = oracle::ambient_term(light, material);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            oracle::Pixel& p = s.expected.pixels[size_t(y * w + x)];
            bool edge = p.object < 0 || !p.interior;
            for (int dy = -kBand; dy <= kBand && !edge; ++dy)
                for (int dx = -kBand; dx <= kBand && !edge; ++dx) {
                    const int u = std::clamp(x + dx, 0, w - 1), v = std::clamp(y + dy, 0, h - 1);
                    edge = s.state[size_t(v * w + u)] != s.state[size_t(y * w + x)] ||
                           s.expected.at(u, v).object != p.object;
                }
            p.interior = !edge;
            s.compared[size_t(y * w + x)] = !edge;
            if (s.state[size_t(y * w + x)] == Occluded)
                p.color = ambient;
        }
    return s;
}

// The compared pixels in `state` on object `object` (-1: any), and how many of them the frame
// shows more than 2/255 away from the expected colour.
struct Count {
    size_t pixels = 0, wrong = 0;
    void add(img::Rgba want, img::Rgba got) {
        ++pixels;
        wrong += std::abs(want.r - got.r) > 2 || std::abs(want.g - got.g) > 2 ||
                 std::abs(want.b - got.b) > 2;
    }
};
Count count(const img::Image& frame, const Shadowed& s, State state, int object = -1) {
    Count c;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const size_t i = size_t(y * frame.width + x);
            if (!s.compared[i] || s.state[i] != state ||
                (object >= 0 && s.expected.at(x, y).object != object))
                continue;
            c.add(to_rgba8(s.expected.at(x, y).color), frame.at(x, y));
        }
    return c;
}

// A frame and the oracle's view of it.
struct Checked {
    img::Image frame;
    Shadowed shadowed;
};

// At least `min_lit` lit pixels compared, and 300 occluded ones.
Checked check(const std::string& tag, const std::vector<std::string>& args, const PointLight& l,
              size_t min_lit = 5000) {
    Checked c{render(LIT_SAMPLE_ID, tag, args, kSize), {}};
    if (c.frame.empty()) {
        ADD_FAILURE() << tag << ": no frame";
        return c;
    }
    const img::Image& frame = c.frame;
    const Shadowed& s = c.shadowed = classify(frame, l, shadows::material());
    // A shadow's edge in the map's texels can land a pixel or two past the band left out around
    // the ray-cast edge, lit where the oracle has shadow: any error on those few, which the
    // counts below bound.
    oracle::expect_agreement(frame, s.expected, tag, artifact_dir(LIT_SAMPLE_ID), 2, 0.995, 500,
                             255);
    const Count occluded = count(frame, s, Occluded), lit = count(frame, s, Lit);
    std::printf("[shadow] %s: %zu of %zu occluded pixels not ambient-only, %zu of %zu lit ones "
                "off the equation\n",
                tag.c_str(), occluded.wrong, occluded.pixels, lit.wrong, lit.pixels);
    EXPECT_GT(occluded.pixels, 300u) << tag << ": the view should show shadows";
    EXPECT_GT(lit.pixels, min_lit) << tag << ": and lit surfaces";
    EXPECT_LE(occluded.wrong, occluded.pixels / 200) << tag << ": occluded pixels are lit";
    EXPECT_LE(lit.wrong, lit.pixels / 200) << tag << ": lit pixels are shadowed";
    return c;
}

std::vector<std::string> bias(int pcf, float constant, float slope) {
    return set("pcf_radius", float(pcf)) + set("depth_bias_constant", constant) +
           set("depth_bias_slope", slope);
}

} // namespace

// However a learner orbits, pans and zooms, the eye stays min_distance from the target (the
// camera's own test): that sphere holds the cube and the sphere, and the eye stays the near
// plane's distance from them.
TEST(ShadowMapping, TheCamerasKeepOutSphereHoldsTheObjects) {
    const OrbitCamera camera = shadows::camera();
    const std::vector<shadows::Object> objects = shadows::objects();
    for (size_t i = 1; i < objects.size(); ++i) // not the floor, which the eye can go under
        for (const Vertex& v : objects[i].mesh.vertices) {
            const glm::vec3 p = glm::vec3(objects[i].model * glm::vec4(v.position, 1.0f));
            EXPECT_LE(glm::length(p - camera.target) + camera.near_plane, camera.min_distance)
                << "object " << i;
        }
}

// The oracle takes the shadow map's frustum from the sample (in_light_view): here it is held to
// geometry worked out by hand. A light outside the sphere around the floor (radius 3 sqrt 2, and
// half a unit to spare) sees it in a square frustum whose sides touch it, half-angle
// asin(radius / d); a light inside it looks at the floor's centre (straight down from above the
// centre, the map's "up" then +z) 1.4 radians, 80 degrees, either side of its axis, the near plane
// a hundredth of a unit from it.
TEST(ShadowMapping, TheLightsFrustumIsWhatThePageSays) {
    auto ndc = [](glm::vec3 light, glm::vec3 p) {
        const glm::vec4 clip = shadows::light_view_proj(light) * glm::vec4(p, 1.0f);
        return glm::vec3(clip) / clip.w;
    };
    // Inside: at height 0.5, a floor point x = 0.5 tan(1.4) away is on the frustum's side.
    const glm::vec3 low{0.0f, 0.5f, 0.0f};
    const float side = 0.5f * std::tan(1.4f);
    EXPECT_NEAR(std::abs(ndc(low, {0.99f * side, 0, 0}).x), 0.99f, 1e-3f);
    EXPECT_NEAR(std::abs(ndc(low, {0, 0, -1.01f * side}).y), 1.01f, 1e-3f);
    EXPECT_NEAR(ndc(low, {0, 0.49f, 0}).z, 0.0f, 1e-3f) << "the near plane";
    // Outside: the point where a ray from the light grazes the sphere, across the axis.
    const glm::vec3 high = shadows::light().position;
    const float radius = 3.0f * std::sqrt(2.0f) + 0.5f, d = glm::length(high);
    const float half_angle = std::asin(radius / d);
    const glm::vec3 axis = -high / d, across = glm::normalize(glm::cross(axis, {0, 1, 0}));
    const glm::vec3 grazing =
        high +
        d * std::cos(half_angle) * (std::cos(half_angle) * axis + std::sin(half_angle) * across);
    EXPECT_NEAR(glm::length(grazing), radius, 1e-4f);
    EXPECT_NEAR(std::abs(ndc(high, grazing).x), 1.0f, 1e-3f);
    EXPECT_NEAR(std::abs(ndc(high, grazing).y), 0.0f, 1e-3f);
}

TEST(ShadowMapping, DefaultFrameAndHelp) {
    check("default", {}, shadows::light());
    expect_parameters(LIT_SAMPLE_ID,
                      {"light_position", "shadow_map_size", "depth_bias_constant",
                       "depth_bias_slope", "pcf_radius", "depth_bias"},
                      {"B", "P", "Left", "Right", "Up", "Down", "PageUp", "PageDown"});
}

TEST(ShadowMapping, LightFromTheLeftWithoutPcf) {
    PointLight light = shadows::light();
    light.position = {-3.0f, 4.0f, 1.5f};
    check("left", set("light_position", light.position) + bias(0, shadows::kBiasConstant, 1.0f),
          light);
}

// A light behind the objects as the camera sees them: the floor's highlight, half way between
// the light and the eye, falls in their shadows, which must take it away with the diffuse term.
// Without PCF: from here the penumbra on the floor is wider than the band the comparison leaves
// out around a shadow's edge.
TEST(ShadowMapping, ShadowsTakeTheHighlightAway) {
    PointLight light = shadows::light();
    light.position = {-2.0f, 3.0f, -2.0f};
    check("behind", set("light_position", light.position) + bias(0, shadows::kBiasConstant, 1.0f),
          light);
}

// A light low and near the scene: the floor far from it lies outside the light's frustum, which
// the shadow map does not cover, and is lit (nothing outside the frustum casts a shadow). At the
// largest map: at such a grazing light the default one's texels make shadow edges steps wider
// than the band the comparison leaves out.
TEST(ShadowMapping, WhatTheLightsFrustumLeavesOutIsLit) {
    PointLight light = shadows::light();
    light.position = {2.0f, 1.0f, 0.0f};
    check("low", set("light_position", light.position) + set("shadow_map_size", 2048.0f), light);
}

// A light just above the floor's centre, whose frustum (80 degrees either side of straight down)
// ends on the floor: shadows reach the frustum's edge and stop there, the floor beyond is lit.
// Near its rim a ray from the light runs almost level, and the cube's part it crosses lies within
// a few hundredths of the light's height: the frustum's near plane must be closer still, or that
// part is missing from the map and light falls into the far end of the cube's shadow.
TEST(ShadowMapping, ShadowsReachTheEdgeOfTheLightsFrustum) {
    PointLight light = shadows::light();
    light.position = {0.0f, 0.5f, 0.0f};
    const Checked c = check("frustum-edge", set("light_position", light.position), light);
    ASSERT_FALSE(c.frame.empty());
    // The occluded pixels in the frustum's outer tenth, and the lit ones there and just past it:
    // PCF's taps at the rim stay in the square the depth pass drew (the texels past it hold
    // nothing the map was given).
    Count rim, rim_lit;
    for (int y = 0; y < c.frame.height; ++y)
        for (int x = 0; x < c.frame.width; ++x) {
            const oracle::Pixel& p = c.shadowed.expected.at(x, y);
            const size_t i = size_t(y * c.frame.width + x);
            const float ndc = in_light_view(light.position, p.surface.position);
            if (!c.shadowed.compared[i] || ndc <= 0.9f)
                continue;
            if (c.shadowed.state[i] == Occluded && ndc <= 1.0f)
                rim.add(to_rgba8(p.color), c.frame.at(x, y));
            if (c.shadowed.state[i] == Lit && ndc <= 1.1f)
                rim_lit.add(to_rgba8(p.color), c.frame.at(x, y));
        }
    std::printf("[frustum] %zu of %zu occluded pixels in the frustum's outer tenth lit, %zu of "
                "%zu lit ones about its edge shadowed\n",
                rim.wrong, rim.pixels, rim_lit.wrong, rim_lit.pixels);
    EXPECT_GT(rim.pixels, 50u) << "the shadows should reach the frustum's edge";
    EXPECT_EQ(rim.wrong, 0u);
    EXPECT_GT(rim_lit.pixels, 500u);
    EXPECT_EQ(rim_lit.wrong, 0u);
}

// A light at the floor's centre, where the light's view has no direction to look in: the floor
// sees it edge-on, so only the faces of the objects turned to it are lit (a few hundred pixels at
// this size), as the equation has them.
TEST(ShadowMapping, ALightAtTheFloorsCentreLightsWhatFacesIt) {
    PointLight light = shadows::light();
    light.position = glm::vec3(0.0f);
    check("centre", set("light_position", light.position), light, 50);
}

// Acne: with no bias half the comparisons on the lit floor fail; with the plane's bound, slope
// factor 2r + 1, none do, for a single comparison and for a PCF kernel alike.
TEST(ShadowMapping, BiasRemovesAcne) {
    const PointLight light = shadows::light();
    struct Case {
        std::string tag;
        int pcf;
        float constant, slope;
        bool acne;
    };
    const Case cases[] = {{"no-bias", 0, 0.0f, 0.0f, true},
                          {"bias-r0", 0, shadows::kBiasConstant, 1.0f, false},
                          {"bias-r2", 2, shadows::kBiasConstant, 5.0f, false}};
    for (const Case& c : cases) {
        const img::Image frame =
            render(LIT_SAMPLE_ID, c.tag, bias(c.pcf, c.constant, c.slope), kSize);
        ASSERT_FALSE(frame.empty());
        const Shadowed s = classify(frame, light, shadows::material());
        const Count floor = count(frame, s, Lit, 0);
        std::printf("[acne] %s: %zu of %zu lit floor pixels falsely shadowed\n", c.tag.c_str(),
                    floor.wrong, floor.pixels);
        ASSERT_GT(floor.pixels, 5000u) << c.tag;
        if (c.acne)
            EXPECT_GT(floor.wrong, floor.pixels / 5) << c.tag << ": expected acne";
        else
            EXPECT_EQ(floor.wrong, 0u) << c.tag << ": acne remains";
    }
}

// Where faces meet, at the cube's edges and between the sphere's facets, PCF reads across the
// edge: the plane's bound leaves specks there, and the default bias none on any object.
TEST(ShadowMapping, DefaultBiasLeavesNoAcneWhereFacesMeet) {
    const PointLight light = shadows::light();
    const std::string size = "480x360"; // the docs picture's size: specks are a pixel or two
    const float plane_bound = 2.0f * shadows::kPcfRadius + 1.0f;
    for (const float slope : {plane_bound, shadows::kBiasSlope}) {
        const std::string tag = "edges-slope-" + text(slope);
        const img::Image frame = render(
            LIT_SAMPLE_ID, tag, bias(shadows::kPcfRadius, shadows::kBiasConstant, slope), size);
        ASSERT_FALSE(frame.empty());
        const Shadowed s = classify(frame, light, shadows::material());
        const Count cube = count(frame, s, Lit, 1), sphere = count(frame, s, Lit, 2);
        std::printf("[acne] %s: falsely shadowed, %zu of %zu lit cube pixels, %zu of %zu sphere\n",
                    tag.c_str(), cube.wrong, cube.pixels, sphere.wrong, sphere.pixels);
        ASSERT_GT(cube.pixels, 2000u);
        ASSERT_GT(sphere.pixels, 2000u);
        if (slope == shadows::kBiasSlope) {
            EXPECT_EQ(cube.wrong + sphere.wrong + count(frame, s, Lit, 0).wrong, 0u)
                << tag << ": acne remains at the default bias";
        } else {
            EXPECT_GT(cube.wrong, 10u) << tag << ": the plane's bound should leave specks";
            EXPECT_GT(sphere.wrong, 10u) << tag << ": the plane's bound should leave specks";
        }
    }
}

// PCF from its definition, on a map coarse enough that its texels show. The map stores, at each
// texel's centre, the depth of the nearest surface along the light's ray through it, pushed
// back by the slope-scaled bias (slope factor x the triangle's largest depth change per texel;
// the constant part is a few units of a float's resolution, nothing here); a point's visibility
// is the share of the (2r + 1)^2 texels around its spot (nearest texel, one texel apart,
// clamped to the drawn part) whose stored depth is not nearer than the point's.
TEST(ShadowMapping, PcfIsTheShareOfLitTexelsAround) {
    const PointLight l = shadows::light();
    const int map = 64, r = 2;
    const img::Image frame =
        render(LIT_SAMPLE_ID, "pcf",
               set("shadow_map_size", float(map)) + set("pcf_radius", float(r)), kSize);
    ASSERT_FALSE(frame.empty());
    const oracle::Light light = to_oracle(l);
    const oracle::Material material = to_oracle(shadows::material());
    oracle::Expected expected = expect_unshadowed(frame, l, shadows::material());
    const std::vector<Occluder> scene = occluders(shadows::objects());
    const glm::mat4 view_proj = shadows::light_view_proj(l.position);
    const glm::mat4 unproject = glm::inverse(view_proj);
    // World to the map's window: x and y in texels, z the depth.
    auto window = [&](glm::vec3 p) {
        const glm::vec4 clip = view_proj * glm::vec4(p, 1.0f);
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        return glm::vec3((glm::vec2(ndc) * 0.5f + 0.5f) * float(map), ndc.z);
    };
    auto depth_at = [&](glm::vec2 texel_centre) {
        const glm::vec2 ndc = texel_centre / float(map) * 2.0f - 1.0f;
        const glm::vec4 far = unproject * glm::vec4(ndc, 0.5f, 1.0f);
        const Ray ray{l.position, glm::normalize(glm::vec3(far) / far.w - l.position)};
        float nearest = 1e30f;
        const std::array<glm::vec3, 3>* hit = nullptr;
        for (const Occluder& o : scene)
            for (const auto& t : o.triangles)
                if (auto h = intersect_triangle(ray, t[0], t[1], t[2]); h && h->distance < nearest)
                    nearest = h->distance, hit = &t;
        if (!hit)
            return 1.0f; // the cleared map
        const glm::vec3 a = window((*hit)[0]), b = window((*hit)[1]), c = window((*hit)[2]);
        const glm::vec3 n = glm::cross(b - a, c - a); // the plane's z gradient: -n.xy / n.z
        const float m = std::max(std::abs(n.x), std::abs(n.y)) / std::abs(n.z);
        const float z = window(ray.origin + nearest * ray.direction).z;
        return std::min(z + shadows::kBiasSlope * m, 1.0f);
    };
    std::vector<float> stored(size_t(map * map));
    for (int y = 0; y < map; ++y)
        for (int x = 0; x < map; ++x)
            stored[size_t(y * map + x)] = depth_at(glm::vec2(x, y) + 0.5f);
    const glm::vec3 ambient = oracle::ambient_term(light, material);
    size_t penumbra = 0;
    for (oracle::Pixel& p : expected.pixels) {
        if (p.object != 0) {
            p.interior = false; // the floor only
            continue;
        }
        const glm::vec3 at = window(p.surface.position);
        int lit = 0;
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
                const glm::vec2 t = glm::clamp(glm::vec2(at) + glm::vec2(dx, dy), glm::vec2(0.5f),
                                               glm::vec2(float(map) - 0.5f));
                lit += at.z <= stored[size_t(int(t.y) * map + int(t.x))];
            }
        const float visibility = float(lit) / float((2 * r + 1) * (2 * r + 1));
        penumbra += visibility > 0.0f && visibility < 1.0f;
        p.color = ambient + visibility * (p.color - ambient);
    }
    EXPECT_GT(penumbra, 1000u) << "the case should show wide soft edges";
    oracle::expect_agreement(frame, expected, "pcf", artifact_dir(LIT_SAMPLE_ID), 2, 0.999);
}

// Peter-panning: a bias far past the acne-free point pushes the floor's stored depth below the
// cube's foot, so floor pixels a ray finds blocked by the cube are lit; at the default none are.
TEST(ShadowMapping, TooMuchBiasDetachesTheShadow) {
    const PointLight light = shadows::light();
    size_t wrong[2] = {};
    const float slopes[2] = {shadows::kBiasSlope, 150.0f};
    for (int i = 0; i < 2; ++i) {
        const std::string tag = "slope-" + text(slopes[i]);
        const img::Image frame =
            render(LIT_SAMPLE_ID, tag, bias(shadows::kPcfRadius, shadows::kBiasConstant, slopes[i]),
                   kSize);
        ASSERT_FALSE(frame.empty());
        const Shadowed s = classify(frame, light, shadows::material());
        const Count floor = count(frame, s, Occluded, 0);
        std::printf("[peter-panning] %s: %zu of %zu occluded floor pixels lit\n", tag.c_str(),
                    floor.wrong, floor.pixels);
        ASSERT_GT(floor.pixels, 200u) << tag;
        wrong[i] = floor.wrong;
    }
    EXPECT_EQ(wrong[0], 0u) << "the default bias should keep the shadow attached";
    EXPECT_GT(wrong[1], 20u) << "a huge bias should let light into the shadows";
}
