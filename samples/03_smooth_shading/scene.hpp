// The scene of 03_smooth_shading, shared with its test: 02's corner cube, and one quad split
// into triangles along either diagonal.
#pragma once

#include "../02_flat_shading/scene.hpp"

namespace smooth {

using corner_cube::camera;
using corner_cube::model;

// Panels, left to right: the cube, the quad split A-C, the quad split B-D.
inline constexpr uint32_t kPanels = 3;
inline constexpr VkExtent2D kSize{1200, 400};

// Quad corners A, B, C, D counter-clockwise in the XY plane, facing +Z.
inline const glm::vec3 quad_colors[4] = {
    {0.95f, 0.20f, 0.15f}, {0.10f, 0.10f, 0.10f}, {0.20f, 0.40f, 0.95f}, {0.95f, 0.95f, 0.95f}};

// `diagonal_ac`: triangles ABC + ACD (the A-C edge is shared); otherwise ABD + BCD.
inline lit::MeshData quad(bool diagonal_ac) {
    lit::MeshData m;
    const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int i = 0; i < 4; ++i) {
        lit::Vertex v;
        v.position = {1.2f * corners[i], 0};
        v.color = glm::vec4(quad_colors[i], 1);
        m.vertices.push_back(v);
    }
    if (diagonal_ac)
        m.indices = {0, 1, 2, 0, 2, 3};
    else
        m.indices = {0, 1, 3, 1, 2, 3};
    return m;
}

} // namespace smooth
