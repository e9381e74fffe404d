// The scene of 02_flat_shading (and 03_smooth_shading's cube), shared with the tests: a cube
// whose eight corners are shared by its faces and each carry a colour.
#pragma once

#include "camera.hpp"
#include "mesh.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace corner_cube {

inline lit::OrbitCamera camera() {
    return {.yaw = 0.6f, .pitch = 0.45f, .distance = 5.0f};
}

// Corner i sits at (x, y, z) = (bit 2, bit 1, bit 0 of i) mapped to -1/+1.
inline const glm::vec3 colors[8] = {
    {0.90f, 0.30f, 0.25f}, {0.95f, 0.75f, 0.20f}, {0.30f, 0.70f, 0.35f}, {0.25f, 0.55f, 0.90f},
    {0.60f, 0.35f, 0.80f}, {0.95f, 0.95f, 0.95f}, {0.20f, 0.80f, 0.80f}, {0.95f, 0.45f, 0.70f}};

// Each face counter-clockwise from outside, starting at its provoking corner: the corner whose
// colour a flat-shaded face takes. The six are distinct, so every face gets its own colour.
struct Face {
    glm::vec3 normal;
    uint32_t corners[4];
};
inline const Face faces[6] = {{{1, 0, 0}, {7, 5, 4, 6}}, {{-1, 0, 0}, {0, 1, 3, 2}},
                              {{0, 1, 0}, {6, 2, 3, 7}}, {{0, -1, 0}, {1, 0, 4, 5}},
                              {{0, 0, 1}, {3, 1, 5, 7}}, {{0, 0, -1}, {4, 0, 2, 6}}};

inline lit::MeshData mesh() {
    lit::MeshData m;
    for (uint32_t i = 0; i < 8; ++i) {
        lit::Vertex v;
        v.position = {i & 4 ? 1 : -1, i & 2 ? 1 : -1, i & 1 ? 1 : -1};
        v.color = glm::vec4(colors[i], 1);
        m.vertices.push_back(v);
    }
    // Both triangles of a face start at its provoking corner.
    for (const Face& f : faces) {
        const uint32_t* c = f.corners;
        m.indices.insert(m.indices.end(), {c[0], c[1], c[2], c[0], c[2], c[3]});
    }
    return m;
}

inline float default_spin = 0.5f; // radians per second about +Y

inline glm::mat4 model(float time, float spin) {
    return lit::turned(time * spin);
}

} // namespace corner_cube
