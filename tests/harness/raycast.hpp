// The CPU side of every pixel check: a camera ray through a pixel centre, intersected with the
// same mesh the GPU draws. Barycentric weights of a hit in world space are exactly the
// rasterizer's perspective-correct interpolation weights, so attributes interpolated with them
// are what a shader receives, computed without the GPU.
#pragma once

#include "camera.hpp"
#include "imagecheck.hpp"
#include "mesh.hpp"

#include <optional>

namespace lit::test {

struct Ray {
    glm::vec3 origin, direction; // direction normalised
};

struct Viewport {
    float x = 0, y = 0, width = 0, height = 0; // in pixels of the whole frame, y down
};

// The ray through (px, py) in frame pixel coordinates (y down, pixel centres at +0.5) for a
// camera drawing into `viewport`.
Ray camera_ray(const OrbitCamera& camera, const Viewport& viewport, float px, float py);

struct Hit {
    float distance;
    uint32_t triangle;     // index of the first of its three indices / 3
    glm::vec3 barycentric; // weights of the triangle's vertices 0, 1, 2
    glm::vec3 position;    // world space
};

// Where `ray` meets triangle (p0, p1, p2), if the triangle faces it (counter-clockwise as seen
// along the ray; the GPU culls back faces): the distance, and the barycentric weights of the
// three corners.
struct TriangleHit {
    float distance;
    glm::vec3 barycentric;
};
std::optional<TriangleHit> intersect_triangle(const Ray& ray, glm::vec3 p0, glm::vec3 p1,
                                              glm::vec3 p2);

// The nearest front-facing triangle of `mesh` placed at `model` along `ray`.
std::optional<Hit> intersect(const MeshData& mesh, const glm::mat4& model, const Ray& ray);

// The vertex indices of a triangle.
std::array<uint32_t, 3> corners(const MeshData& mesh, uint32_t triangle);

// Attribute interpolation with a hit's weights.
glm::vec4 interpolate_color(const MeshData& mesh, const Hit& hit);

// A pixel is interior when the rays through its four corners hit the same triangle as its
// centre (or, with `same_object`, hit the object at all): pixels on an edge are excluded from
// exact comparisons, since which side covers them is the rasterizer's tie-break, not lighting.
struct PixelHit {
    std::optional<Hit> centre;
    bool interior_triangle = false;
    bool interior_object = false;
};
PixelHit cast_pixel(const OrbitCamera& camera, const Viewport& viewport, const MeshData& mesh,
                    const glm::mat4& model, int px, int py);

} // namespace lit::test

namespace lit::test {

// A colour as the GPU stores it in an 8-bit UNORM target (round to nearest).
img::Rgba to_rgba8(glm::vec3 c);

// The viewport of a whole frame, or of panel i of n side-by-side columns (as Frame::column).
Viewport full_frame(const img::Image& image);
Viewport column(const img::Image& image, uint32_t i, uint32_t n);

} // namespace lit::test
