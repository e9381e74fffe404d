#include "raycast.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace lit::test {

Ray camera_ray(const OrbitCamera& camera, const Viewport& vp, float px, float py) {
    const glm::vec2 ndc{(px - vp.x) / vp.width * 2 - 1, 1 - (py - vp.y) / vp.height * 2};
    const glm::mat4 inverse = glm::inverse(camera.projection(vp.width / vp.height) * camera.view());
    glm::vec4 near = inverse * glm::vec4(ndc, 0, 1);
    glm::vec4 far = inverse * glm::vec4(ndc, 1, 1);
    glm::vec3 a = glm::vec3(near) / near.w, b = glm::vec3(far) / far.w;
    return {camera.eye(), glm::normalize(b - a)};
}

std::array<uint32_t, 3> corners(const MeshData& mesh, uint32_t triangle) {
    return {mesh.indices[3 * triangle], mesh.indices[3 * triangle + 1],
            mesh.indices[3 * triangle + 2]};
}

std::optional<TriangleHit> intersect_triangle(const Ray& ray, glm::vec3 p0, glm::vec3 p1,
                                              glm::vec3 p2) {
    // Moller-Trumbore; a non-positive determinant is a back face (or one seen edge-on).
    const glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
    const glm::vec3 p = glm::cross(ray.direction, e2);
    const float det = glm::dot(e1, p);
    if (det <= 1e-12f)
        return std::nullopt;
    const glm::vec3 s = ray.origin - p0;
    const float u = glm::dot(s, p) / det;
    if (u < 0 || u > 1)
        return std::nullopt;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(ray.direction, q) / det;
    if (v < 0 || u + v > 1)
        return std::nullopt;
    const float d = glm::dot(e2, q) / det;
    if (d <= 0)
        return std::nullopt;
    return TriangleHit{d, {1 - u - v, u, v}};
}

std::optional<Hit> intersect(const MeshData& mesh, const glm::mat4& model, const Ray& ray) {
    std::optional<Hit> best;
    const uint32_t triangles = uint32_t(mesh.indices.size() / 3);
    for (uint32_t t = 0; t < triangles; ++t) {
        auto [i0, i1, i2] = corners(mesh, t);
        const glm::vec3 p0 = model * glm::vec4(mesh.vertices[i0].position, 1);
        const glm::vec3 p1 = model * glm::vec4(mesh.vertices[i1].position, 1);
        const glm::vec3 p2 = model * glm::vec4(mesh.vertices[i2].position, 1);
        const auto hit = intersect_triangle(ray, p0, p1, p2);
        if (!hit || (best && hit->distance >= best->distance))
            continue;
        best = Hit{hit->distance, t, hit->barycentric, ray.origin + hit->distance * ray.direction};
    }
    return best;
}

glm::vec4 interpolate_color(const MeshData& mesh, const Hit& hit) {
    auto [i0, i1, i2] = corners(mesh, hit.triangle);
    return hit.barycentric.x * mesh.vertices[i0].color +
           hit.barycentric.y * mesh.vertices[i1].color +
           hit.barycentric.z * mesh.vertices[i2].color;
}

PixelHit cast_pixel(const OrbitCamera& camera, const Viewport& vp, const MeshData& mesh,
                    const glm::mat4& model, int px, int py) {
    PixelHit out;
    out.centre = intersect(mesh, model, camera_ray(camera, vp, px + 0.5f, py + 0.5f));
    out.interior_triangle = out.interior_object = true;
    const float offsets[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    for (const auto& o : offsets) {
        auto h = intersect(mesh, model, camera_ray(camera, vp, px + o[0], py + o[1]));
        if (h.has_value() != out.centre.has_value())
            out.interior_object = false;
        if (!h || !out.centre || h->triangle != out.centre->triangle)
            out.interior_triangle = false;
    }
    if (!out.centre) // a background pixel is interior when no corner touches the object
        out.interior_triangle = out.interior_object;
    return out;
}

} // namespace lit::test

namespace lit::test {

img::Rgba to_rgba8(glm::vec3 c) {
    auto q = [](float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    return {q(c.r), q(c.g), q(c.b), 255};
}

Viewport full_frame(const img::Image& image) {
    return {0, 0, float(image.width), float(image.height)};
}

Viewport column(const img::Image& image, uint32_t i, uint32_t n) {
    // Integer edges, exactly as the framework splits the frame.
    const uint32_t w = uint32_t(image.width);
    const uint32_t x0 = w * i / n, x1 = w * (i + 1) / n;
    return {float(x0), 0, float(x1 - x0), float(image.height)};
}

} // namespace lit::test
