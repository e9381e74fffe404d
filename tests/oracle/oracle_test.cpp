// The oracle on cases small enough to work out by hand, so the sample tests stand on
// something checked independently of any GPU.
#include "cpu_texture.hpp"
#include "oracle.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::oracle;

namespace {

constexpr float kEps = 1e-5f;

void expect_near(glm::vec3 got, glm::vec3 want, float eps = kEps) {
    EXPECT_NEAR(got.x, want.x, eps);
    EXPECT_NEAR(got.y, want.y, eps);
    EXPECT_NEAR(got.z, want.z, eps);
}

// A white light and a material whose channels differ, so a swapped channel shows.
Light white_light(glm::vec3 position) {
    return {.position = position,
            .ambient = glm::vec3(0.2f),
            .diffuse = glm::vec3(1.0f),
            .specular = glm::vec3(1.0f)};
}
const Material kMaterial{.ambient = {0.5f, 0.25f, 1.0f},
                         .diffuse = {0.5f, 0.25f, 1.0f},
                         .specular = {1.0f, 0.5f, 0.25f},
                         .shininess = 2.0f};
const Surface kFloor{.position = {0, 0, 0}, .normal = {0, 1, 0}}; // the origin of the XZ plane

} // namespace

TEST(Terms, AmbientIsLightTimesMaterial) {
    Light light = white_light({0, 2, 0});
    light.ambient = {0.5f, 1.0f, 0.2f};
    expect_near(ambient_term(light, kMaterial), {0.25f, 0.25f, 0.2f});
}

TEST(Terms, DiffuseUnderALightStraightAbove) {
    // L = N: cos = 1, the full diffuse colour.
    expect_near(diffuse_term(white_light({0, 2, 0}), kMaterial, kFloor), kMaterial.diffuse);
    // From (2, 0, 0) the light at (0, 2, 0) is 45 degrees off the normal: cos = 1/sqrt(2).
    const Surface off{.position = {2, 0, 0}, .normal = {0, 1, 0}};
    expect_near(diffuse_term(white_light({0, 2, 0}), kMaterial, off),
                kMaterial.diffuse / std::sqrt(2.0f));
}

TEST(Terms, NoDiffuseLightPastTheTerminator) {
    // Light in the plane (L.N = 0) and below it (L.N < 0): nothing, never negative.
    expect_near(diffuse_term(white_light({3, 0, 0}), kMaterial, kFloor), glm::vec3(0));
    expect_near(diffuse_term(white_light({1, -2, 0}), kMaterial, kFloor), glm::vec3(0));
}

TEST(Terms, AttenuationAtKnownDistances) {
    Light light = white_light({0, 2, 0});
    light.kc = 1.0f;
    light.kl = 0.5f;
    light.kq = 0.25f;
    EXPECT_NEAR(attenuation(light, 2.0f), 1.0f / 3.0f, kEps); // 1 / (1 + 1 + 1)
    EXPECT_NEAR(attenuation(light, 0.0f), 1.0f, kEps);
    EXPECT_NEAR(attenuation(light, 4.0f), 1.0f / 7.0f, kEps); // 1 / (1 + 2 + 4)
    EXPECT_NEAR(light_distance(light, kFloor), 2.0f, kEps);
    // In the equation it scales diffuse and specular, not ambient.
    const glm::vec3 eye{0, 5, 0};
    const glm::vec3 full = lighting(light, kMaterial, {}, kFloor, eye);
    const glm::vec3 unattenuated = ambient_term(light, kMaterial) +
                                   diffuse_term(light, kMaterial, kFloor) +
                                   specular_term(light, kMaterial, kFloor, eye);
    expect_near(full, ambient_term(light, kMaterial) +
                          (unattenuated - ambient_term(light, kMaterial)) / 3.0f);
}

TEST(Terms, SpecularPeaksWhereNormalEqualsHalfVector) {
    // Light and eye mirrored about the normal: H = N, so max(H.N, 0)^s = 1 for any s.
    const Light light = white_light({-1, 1, 0});
    for (float s : {1.0f, 8.0f, 128.0f}) {
        Material m = kMaterial;
        m.shininess = s;
        expect_near(specular_term(light, m, kFloor, {1, 1, 0}), m.specular);
    }
    // Light straight above, eye 45 degrees off: H is 22.5 degrees off N, and
    // cos(22.5)^2 = (1 + cos 45) / 2.
    const float want = (1.0f + 1.0f / std::sqrt(2.0f)) / 2.0f;
    expect_near(specular_term(white_light({0, 3, 0}), kMaterial, kFloor, {2, 2, 0}),
                want * kMaterial.specular);
}

TEST(Terms, NoSpecularWhereTheLightDoesNotReach) {
    // The light just below the plane, the eye above: H.N > 0, but L.N < 0, so no highlight.
    const Light below = white_light({5, -0.1f, 0});
    const glm::vec3 eye{-1, 3, 0};
    const glm::vec3 H = glm::normalize(to_light(below, kFloor) + glm::normalize(eye));
    ASSERT_GT(glm::dot(H, kFloor.normal), 0.3f) << "the case must have a half vector above";
    expect_near(specular_term(below, kMaterial, kFloor, eye), glm::vec3(0));
    // And exactly in the plane (L.N = 0).
    expect_near(specular_term(white_light({5, 0, 0}), kMaterial, kFloor, eye), glm::vec3(0));
}

TEST(Terms, TermSwitches) {
    const Light light = white_light({0, 2, 0});
    const glm::vec3 eye{1, 1, 0};
    const glm::vec3 a = ambient_term(light, kMaterial), d = diffuse_term(light, kMaterial, kFloor),
                    s = specular_term(light, kMaterial, kFloor, eye);
    ASSERT_GT(s.x, 0.1f);
    expect_near(lighting(light, kMaterial, {true, false, false}, kFloor, eye), a);
    expect_near(lighting(light, kMaterial, {false, true, false}, kFloor, eye), d);
    expect_near(lighting(light, kMaterial, {false, false, true}, kFloor, eye), s);
    expect_near(lighting(light, kMaterial, {}, kFloor, eye), a + d + s);
}

TEST(Highlight, PointWhereNormalIsTheHalfVector) {
    // Light and eye on the +Z axis: the highlight is the sphere's +Z pole.
    expect_near(highlight_point({0, 0, 0}, 1, {0, 0, 5}, {0, 0, 3}), {0, 0, 1});
    // A general case satisfies N = H to float precision.
    const glm::vec3 c{0.5f, -0.2f, 0.1f}, light{3, 2.5f, 1}, eye{1.8f, 1.4f, 3.3f};
    const glm::vec3 p = highlight_point(c, 1.5f, light, eye);
    EXPECT_NEAR(glm::length(p - c), 1.5f, kEps);
    const glm::vec3 H = glm::normalize(glm::normalize(light - p) + glm::normalize(eye - p));
    EXPECT_GT(glm::dot(H, glm::normalize(p - c)), 1.0f - 1e-6f);
}

// A quad on the XZ plane seen from straight above, lit from straight above its centre.
class FrameTest : public ::testing::Test {
protected:
    const MeshData plane = make_plane(1.0f, 1);
    const OrbitCamera camera{.yaw = 0, .pitch = 1.5f, .distance = 3};
    const test::Viewport vp{0, 0, 64, 64};
    const Light light = white_light({0, 1, 0});
    const Terms diffuse_only{false, true, false};
    Shader shader = equation(light, kMaterial, diffuse_only, camera.eye());

    Expected cast(Shading shading) const {
        return expect(camera, vp, 64, 64, {{&plane, glm::mat4(1), shading}}, shader);
    }
};

TEST_F(FrameTest, PerPixelEvaluatesAtTheHit) {
    const Expected e = cast(Shading::PerPixel);
    size_t interior = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const Pixel& p = e.at(x, y);
            if (p.object < 0)
                continue;
            interior += p.interior;
            // The plane is y = 0; the light straight above a point at (x, z) is at height 1:
            // cos = 1 / sqrt(1 + x^2 + z^2).
            EXPECT_NEAR(p.surface.position.y, 0.0f, kEps);
            const float r2 = p.surface.position.x * p.surface.position.x +
                             p.surface.position.z * p.surface.position.z;
            expect_near(p.color, kMaterial.diffuse / std::sqrt(1 + r2), 1e-4f);
        }
    EXPECT_GT(interior, 500u);
    // The centre is brightest: directly under the light.
    EXPECT_GT(e.at(32, 32).color.x, e.at(32, 12).color.x);
}

TEST_F(FrameTest, PerVertexInterpolatesTheCornerColours) {
    // The four corners are equally far from the light: Gouraud makes the whole quad their
    // colour, the per-pixel highlight under the light disappears.
    const Expected e = cast(Shading::PerVertex);
    const glm::vec3 corner =
        kMaterial.diffuse / std::sqrt(3.0f); // light at (0,1,0), corner (1,0,1)
    size_t hits = 0;
    for (const Pixel& p : e.pixels)
        if (p.object >= 0) {
            ++hits;
            expect_near(p.color, corner, 1e-4f);
        }
    EXPECT_GT(hits, 500u);
}

TEST_F(FrameTest, FlatTakesTheProvokingVertexAndExcludesTriangleEdges) {
    const Expected e = cast(Shading::Flat);
    const glm::vec3 corner = kMaterial.diffuse / std::sqrt(3.0f);
    size_t edge = 0;
    for (const Pixel& p : e.pixels)
        if (p.object >= 0) {
            expect_near(p.color, corner, 1e-4f);
            edge += !p.interior;
        }
    // The diagonal between the two triangles is an edge for flat shading, not for per-pixel.
    size_t edge_per_pixel = 0;
    for (const Pixel& p : cast(Shading::PerPixel).pixels)
        edge_per_pixel += p.object >= 0 && !p.interior;
    EXPECT_GT(edge, edge_per_pixel + 30);
}

TEST_F(FrameTest, CompareReportsAgreementAndTheWorstPixel) {
    const Expected e = cast(Shading::PerPixel);
    img::Image frame = e.image({0.1f, 0.1f, 0.1f});
    Agreement same = compare(frame, e, 2);
    EXPECT_EQ(same.fraction_within(), 1.0);
    EXPECT_EQ(same.diff.max_error, 0);

    // Spoil interior pixels: 0.3% passes the 99.5% rule, 1% does not.
    std::vector<std::pair<int, int>> interior;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            if (e.at(x, y).object >= 0 && e.at(x, y).interior)
                interior.emplace_back(x, y);
    auto spoil = [&](double fraction) {
        img::Image f = frame;
        const size_t n = size_t(fraction * double(interior.size()) + 0.5);
        for (size_t i = 0; i < n; ++i) {
            auto [x, y] = interior[i * interior.size() / n];
            f.at(x, y).g = uint8_t(f.at(x, y).g + (i == 0 ? 40 : 10));
        }
        return compare(f, e, 2);
    };
    const Agreement few = spoil(0.003), many = spoil(0.01);
    EXPECT_GE(few.fraction_within(), 0.995);
    EXPECT_LT(many.fraction_within(), 0.995);
    EXPECT_EQ(many.diff.max_error, 40);
    EXPECT_EQ(many.diff.worst_x, interior[0].first);
    EXPECT_EQ(many.diff.worst_y, interior[0].second);
    EXPECT_NE(many.describe().find("max error 40"), std::string::npos) << many.describe();
}

TEST(Project, PixelOfAPointMatchesTheRayThroughIt) {
    const OrbitCamera camera{.yaw = 0.5f, .pitch = 0.35f, .distance = 3.6f};
    const test::Viewport vp{120, 0, 120, 120};
    const glm::vec2 px = project(camera, vp, {0.3f, 0.4f, 0.5f});
    const test::Ray ray = test::camera_ray(camera, vp, px.x, px.y);
    const glm::vec3 to_point = glm::normalize(glm::vec3(0.3f, 0.4f, 0.5f) - ray.origin);
    EXPECT_GT(glm::dot(to_point, ray.direction), 1.0f - 1e-6f);
}

TEST(Casting, HitsAreTheHarnessRayCasters) {
    // The oracle only tests the triangles whose projection is near a pixel; the harness tests
    // them all. They must find the same triangle and the same interior pixels.
    const MeshData sphere = make_sphere(1.0f, 24, 12);
    const OrbitCamera camera{.yaw = 0.5f, .pitch = 0.35f, .distance = 3.6f};
    const test::Viewport vp{40, 0, 80, 60};
    const glm::mat4 model = glm::mat4(1.0f);
    const Expected e = expect(camera, vp, 160, 60, {{&sphere, model, Shading::Flat}},
                              [](const Surface&) { return glm::vec3(0); });
    size_t hits = 0;
    for (int y = 0; y < 60; ++y)
        for (int x = 40; x < 120; ++x) {
            const test::PixelHit h = test::cast_pixel(camera, vp, sphere, model, x, y);
            ASSERT_EQ(h.centre.has_value(), e.at(x, y).object == 0) << x << ", " << y;
            if (!h.centre)
                continue;
            ++hits;
            EXPECT_EQ(int(h.centre->triangle), e.at(x, y).triangle) << x << ", " << y;
            EXPECT_EQ(h.interior_triangle, e.at(x, y).interior) << x << ", " << y;
        }
    EXPECT_GT(hits, 1000u);
}

// ---------------------------------------------------------------------------------------------
// CPU texture sampling

namespace {

// A 4x2 texture whose red channel counts texels: 0, 40, 80, 120 / 160, 200, 240, 255.
ImageData counting_texture() {
    ImageData t{4, 2, {}};
    for (uint8_t r : {0, 40, 80, 120, 160, 200, 240, 255})
        t.rgba.insert(t.rgba.end(), {r, 0, 0, 255});
    return t;
}

} // namespace

TEST(CpuTexture, TexelCentresReturnTexelsAndHalfwayAverages) {
    const oracle::CpuTexture tex(counting_texture(), false, false,
                                 {.address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE});
    // Centre of texel (1, 0): u = 1.5 / 4, v = 0.5 / 2.
    EXPECT_NEAR(tex.sample_lod({1.5f / 4, 0.25f}, 0).r, 40 / 255.0f, 1e-6f);
    // Halfway between texels (1, 0) and (2, 0).
    EXPECT_NEAR(tex.sample_lod({2.0f / 4, 0.25f}, 0).r, 60 / 255.0f, 1e-6f);
    // Clamp to edge: left of the first texel centre is the first texel.
    EXPECT_NEAR(tex.sample_lod({0.0f, 0.25f}, 0).r, 0.0f, 1e-6f);
}

TEST(CpuTexture, RepeatWrapsAround) {
    const oracle::CpuTexture tex(counting_texture(), false, false);
    // u = 0 lies halfway between the last texel (120) and the first (0) of row 0.
    EXPECT_NEAR(tex.sample_lod({0.0f, 0.25f}, 0).r, 60 / 255.0f, 1e-6f);
}

TEST(CpuTexture, LevelOfDetailFollowsTheDerivatives) {
    const oracle::CpuTexture tex(counting_texture(), true, false);
    EXPECT_NEAR(tex.lod({1.0f / 4, 0}, {0, 1.0f / 2}), 0.0f, 1e-6f); // one texel per pixel
    EXPECT_NEAR(tex.lod({2.0f / 4, 0}, {0, 0}), 1.0f, 1e-6f);        // two texels per pixel
    EXPECT_EQ(tex.levels(), 3u);
    // Halfway between levels 0 and 1 (trilinear): level 1 texel 0 is (0 + 40 + 160 + 200) / 4.
    const float l0 = tex.sample_lod({0.5f / 4, 0.25f}, 0).r,
                l1 = tex.sample_lod({0.5f / 4, 0.25f}, 1).r;
    EXPECT_NEAR(tex.sample_lod({0.5f / 4, 0.25f}, 0.5f).r, (l0 + l1) / 2, 1e-6f);
}
