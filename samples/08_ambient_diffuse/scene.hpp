// The scene of 08_ambient_diffuse (and 10_full_lighting), shared with the tests: 04's sphere
// resting on a floor, with the point light close enough that distance matters.
#pragma once

#include "../04_lighting_components/scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace together {

inline lit::OrbitCamera camera() {
    return {.target = {0.0f, -0.4f, 0.0f},
            .yaw = 0.5f,
            .pitch = 0.4f,
            .distance = 6.0f,
            .min_pitch = lit::kAboveTheFloor};
}

using lighting::sphere;

// A 10 x 10 floor the unit sphere at the origin rests on.
inline lit::MeshData floor() {
    return lit::make_plane(5.0f, 4);
}

inline glm::mat4 floor_model() {
    return glm::translate(glm::mat4(1.0f), {0.0f, -1.0f, 0.0f});
}

// d runs from under 2 (the near side of the sphere) to almost 10 (the far corner of the floor).
inline lit::PointLight light() {
    return {.position = {1.8f, 1.6f, 1.4f},
            .ambient = glm::vec3(0.2f),
            .diffuse = glm::vec3(1.0f),
            .specular = glm::vec3(1.0f),
            .kc = 0.4f,
            .kl = 0.15f,
            .kq = 0.06f};
}

// One material for everything, as in the lecture's equation: 04's orange plastic.
using lighting::material;

} // namespace together
