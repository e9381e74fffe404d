// The scene of 11_flat_smooth_lighting, shared with its test: a coarse sphere, once with one
// normal per polygon and once with one per vertex, under 04's light.
#pragma once

#include "../04_lighting_components/scene.hpp"

namespace flat_smooth {

using lighting::camera;

// Panels, left to right: lit per polygon, lit per vertex.
inline constexpr uint32_t kPanels = 2;
inline constexpr VkExtent2D kSize{1000, 500};

// Coarse, so the polygons and the interpolation between vertices show.
inline lit::MeshData smooth_sphere() {
    return lit::make_sphere(1.0f, 16, 8);
}

// The same triangles, each with three vertices of its own carrying the polygon's normal: the
// facet the polygon really is. Its first vertex stays first, so it is the provoking one.
inline lit::MeshData faceted_sphere() {
    const lit::MeshData smooth = smooth_sphere();
    lit::MeshData flat;
    for (size_t t = 0; t + 2 < smooth.indices.size(); t += 3) {
        lit::Vertex v[3];
        for (int i = 0; i < 3; ++i)
            v[i] = smooth.vertices[smooth.indices[t + i]];
        const glm::vec3 n = glm::normalize(
            glm::cross(v[1].position - v[0].position, v[2].position - v[0].position));
        for (lit::Vertex& corner : v) {
            corner.normal = n;
            flat.indices.push_back(uint32_t(flat.vertices.size()));
            flat.vertices.push_back(corner);
        }
    }
    return flat;
}

} // namespace flat_smooth
