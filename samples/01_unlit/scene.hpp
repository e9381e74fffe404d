// The scene of 01_unlit, shared by the sample and its test: a unit cube seen from above one
// corner, turning about +Y.
#pragma once

#include "camera.hpp"
#include "mesh.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace unlit {

inline lit::OrbitCamera camera() {
    return {.yaw = 0.6f, .pitch = 0.45f, .distance = 5.0f};
}

inline glm::vec3 default_color{0.85f, 0.85f, 0.85f};
inline float default_spin = 0.5f; // radians per second

inline glm::mat4 model(float time, float spin) {
    return lit::turned(time * spin);
}

inline lit::MeshData mesh() {
    return lit::make_cube(1.0f);
}

} // namespace unlit
