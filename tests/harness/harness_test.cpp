// The ray caster the pixel checks rely on, and the meshes it intersects, tested against geometry
// worked out by hand and against what the meshes say of themselves.
#include "raycast.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;

namespace {

OrbitCamera front_camera() {
    return {.distance = 5.0f};
} // at (0, 0, 5) looking down -Z

const Viewport kSquare{0, 0, 100, 100};

} // namespace

TEST(Raycast, CentreRayLooksAtTheTarget) {
    const Ray ray = camera_ray(front_camera(), kSquare, 50, 50);
    EXPECT_NEAR(ray.origin.z, 5.0f, 1e-5f);
    EXPECT_NEAR(ray.direction.x, 0.0f, 1e-5f);
    EXPECT_NEAR(ray.direction.y, 0.0f, 1e-5f);
    EXPECT_NEAR(ray.direction.z, -1.0f, 1e-5f);
}

TEST(Raycast, TopRowRayPointsUpByHalfTheFieldOfView) {
    const OrbitCamera camera = front_camera();
    const Ray ray = camera_ray(camera, kSquare, 50, 0); // y = 0 is the top edge
    EXPECT_NEAR(std::atan2(ray.direction.y, -ray.direction.z), camera.fov_y / 2, 1e-4f);
}

// A frame taller than wide (a panel of a side-by-side sample in a tall window): fov_y spans its
// width, so what fits a square frame still fits, and its height sees more.
TEST(Raycast, ATallFramesEdgeRayPointsSidewaysByHalfTheFieldOfView) {
    const OrbitCamera camera = front_camera();
    const Viewport tall{0, 0, 50, 100};
    const Ray left = camera_ray(camera, tall, 0, 50);
    EXPECT_NEAR(std::atan2(-left.direction.x, -left.direction.z), camera.fov_y / 2, 1e-4f);
    const Ray top = camera_ray(camera, tall, 25, 0);
    EXPECT_NEAR(top.direction.y / -top.direction.z, 2.0f * std::tan(camera.fov_y / 2), 1e-4f);
}

// The eye orbits the target at `distance`: yaw turns it around +Y from +Z towards +X, pitch lifts
// it above the horizontal.
TEST(Raycast, TheEyeIsWhereYawAndPitchPutIt) {
    const OrbitCamera camera{.target = {1, 2, 3}, .yaw = 0.5f, .pitch = 0.3f, .distance = 5.0f};
    const Ray centre = camera_ray(camera, kSquare, 50, 50);
    const glm::vec3 expected =
        glm::vec3(1, 2, 3) + 5.0f * glm::vec3(std::cos(0.3f) * std::sin(0.5f), std::sin(0.3f),
                                              std::cos(0.3f) * std::cos(0.5f));
    EXPECT_LT(glm::length(centre.origin - expected), 1e-4f);
    EXPECT_LT(glm::length(centre.direction - glm::normalize(glm::vec3(1, 2, 3) - expected)), 1e-4f);
}

TEST(Raycast, HitsTheCubeFrontFaceAtDistanceFour) {
    const MeshData cube = make_cube(1.0f);
    const auto hit = intersect(cube, glm::mat4(1), camera_ray(front_camera(), kSquare, 50, 50));
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4.0f, 1e-4f);
    EXPECT_NEAR(hit->position.z, 1.0f, 1e-4f);
    EXPECT_NEAR(hit->barycentric.x + hit->barycentric.y + hit->barycentric.z, 1.0f, 1e-5f);
    // The +Z face is the fifth face of make_cube: triangles 8 and 9.
    EXPECT_TRUE(hit->triangle == 8 || hit->triangle == 9) << hit->triangle;
}

TEST(Raycast, MissesBesideTheCubeAndIgnoresBackFaces) {
    const MeshData cube = make_cube(1.0f);
    EXPECT_FALSE(intersect(cube, glm::mat4(1), camera_ray(front_camera(), kSquare, 1, 1)));
    // From inside the cube every face is seen from the back, so the ray finds nothing.
    const Ray inside{{0, 0, 0}, {0, 0, -1}};
    EXPECT_FALSE(intersect(cube, glm::mat4(1), inside));
}

TEST(Raycast, BarycentricWeightsInterpolateVertexColours) {
    MeshData tri;
    tri.vertices.resize(3);
    tri.vertices[0].position = {-1, -1, 0};
    tri.vertices[1].position = {1, -1, 0};
    tri.vertices[2].position = {-1, 1, 0};
    tri.vertices[0].color = {1, 0, 0, 1};
    tri.vertices[1].color = {0, 1, 0, 1};
    tri.vertices[2].color = {0, 0, 1, 1};
    tri.indices = {0, 1, 2};
    // The point (0, -0.5) is 1/4 of A, 1/2 of B, 1/4 of C.
    const Ray ray{{0, -0.5f, 3}, {0, 0, -1}};
    const auto hit = intersect(tri, glm::mat4(1), ray);
    ASSERT_TRUE(hit);
    const glm::vec4 c = interpolate_color(tri, *hit);
    EXPECT_NEAR(c.r, 0.25f, 1e-5f);
    EXPECT_NEAR(c.g, 0.5f, 1e-5f);
    EXPECT_NEAR(c.b, 0.25f, 1e-5f);
}

TEST(Raycast, EdgePixelsAreNotInterior) {
    const MeshData cube = make_cube(1.0f);
    const OrbitCamera camera = front_camera();
    // The cube's front face spans tan^-1(1/4) either side of the centre: find the pixel column
    // where the silhouette falls and check interior flags flip around it.
    int inside = 0, edge = 0;
    for (int x = 0; x < 100; ++x) {
        const PixelHit p = cast_pixel(camera, kSquare, cube, glm::mat4(1), x, 50);
        inside += p.centre.has_value() && p.interior_object;
        edge += !p.interior_object;
    }
    EXPECT_GT(inside, 10);
    EXPECT_GE(edge, 2); // the left and right silhouette
    EXPECT_LE(edge, 4);
}

TEST(Raycast, GpuColourConversionRoundsToNearest) {
    EXPECT_EQ(to_rgba8({0.5f, 0.0f, 1.0f}), (img::Rgba{128, 0, 255, 255}));
    EXPECT_EQ(to_rgba8({-1.0f, 2.0f, 0.1f}), (img::Rgba{0, 255, 26, 255}));
}

TEST(Raycast, ColumnsSplitLikeTheFramework) {
    img::Image frame = img::Image::filled(100, 10, {});
    const Viewport a = column(frame, 0, 3), b = column(frame, 1, 3), c = column(frame, 2, 3);
    EXPECT_EQ(a.x, 0);
    EXPECT_EQ(a.width, 33);
    EXPECT_EQ(b.x, 33);
    EXPECT_EQ(b.width, 33);
    EXPECT_EQ(c.x, 66);
    EXPECT_EQ(c.width, 34);
}

// The generators' meshes, which the GPU draws and the ray caster intersects alike (so a mistake
// in one would be in both, and no frame comparison would see it), checked against what they say
// of themselves: counter-clockwise from the side their normals face, a flat face's normal its
// plane's, each tangent along increasing u with the bitangent towards decreasing v, and the
// surface area of the shape.
TEST(Meshes, GeneratorsAreWoundNormalledAndMappedAsTheySay) {
    constexpr float kPi = 3.14159265f;
    struct Shape {
        const char* name;
        MeshData mesh;
        bool flat;
        float area, area_tolerance; // a tessellated curve is a little smaller than the shape
    };
    const Shape shapes[] = {
        {"cube", make_cube(0.6f), true, 6 * 1.2f * 1.2f, 1e-4f},
        {"plane", make_plane(3.0f), true, 36.0f, 1e-4f},
        {"plane of cells", make_plane(4.0f, 8), true, 64.0f, 1e-4f},
        {"sphere", make_sphere(1.0f, 32, 16), false, 4 * kPi, 0.02f},
        {"torus", make_torus(0.7f, 0.3f, 48, 24), false, 4 * kPi * kPi * 0.7f * 0.3f, 0.01f}};
    for (const Shape& s : shapes) {
        float area = 0;
        for (size_t t = 0; t + 2 < s.mesh.indices.size(); t += 3) {
            const Vertex* v[3] = {&s.mesh.vertices[s.mesh.indices[t]],
                                  &s.mesh.vertices[s.mesh.indices[t + 1]],
                                  &s.mesh.vertices[s.mesh.indices[t + 2]]};
            const glm::vec3 e1 = v[1]->position - v[0]->position,
                            e2 = v[2]->position - v[0]->position;
            const glm::vec3 face = glm::cross(e1, e2);
            area += glm::length(face) / 2;
            if (glm::length(face) < 1e-6f)
                continue; // a pole's sliver
            // dP/du and dP/dv from the triangle's edges and their UV deltas.
            const glm::vec2 d1 = v[1]->uv - v[0]->uv, d2 = v[2]->uv - v[0]->uv;
            const float det = d1.x * d2.y - d2.x * d1.y;
            const glm::vec3 dp_du = (e1 * d2.y - e2 * d1.y) / det,
                            dp_dv = (e2 * d1.x - e1 * d2.x) / det;
            for (const Vertex* p : v) {
                ASSERT_GT(glm::dot(face, p->normal), 0.0f) << s.name << " triangle " << t / 3;
                if (s.flat) {
                    ASSERT_LT(glm::distance(glm::normalize(face), p->normal), 1e-5f)
                        << s.name << " triangle " << t / 3;
                }
                if (std::abs(det) < 1e-9f)
                    continue;
                const glm::vec3 tangent(p->tangent);
                const glm::vec3 bitangent = glm::cross(p->normal, tangent) * p->tangent.w;
                ASSERT_GT(glm::dot(tangent, dp_du), 0.0f) << s.name << " triangle " << t / 3;
                ASSERT_LT(glm::dot(bitangent, dp_dv), 0.0f) << s.name << " triangle " << t / 3;
            }
        }
        EXPECT_NEAR(area, s.area, s.area * s.area_tolerance) << s.name;
        EXPECT_LE(area, s.area * (1 + 1e-4f)) << s.name;
    }
}
