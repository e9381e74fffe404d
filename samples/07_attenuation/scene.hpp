// The scene of 07_attenuation, shared with its test: a floor with a point light hanging low
// over it, so the distance d to the light ranges from 1.2 to beyond 6.
#pragma once

#include "camera.hpp"
#include "lighting.hpp"
#include "mesh.hpp"

namespace floor_light {

inline lit::OrbitCamera camera() {
    return {.yaw = 0.5f, .pitch = 0.75f, .distance = 7.5f, .min_pitch = lit::kAboveTheFloor};
}

// The XZ plane, normal +Y, 8 x 8 units.
inline lit::MeshData floor() {
    return lit::make_plane(4.0f, 8);
}

// kc + kl d + kq d^2 with all three terms weighing in over the floor: near the light the
// constant and linear terms dominate, far away the quadratic one.
inline lit::PointLight light() {
    return {.position = {-0.5f, 1.2f, 0.5f},
            .diffuse = {1.0f, 0.9f, 0.7f},
            .kc = 0.5f,
            .kl = 0.2f,
            .kq = 0.15f};
}

inline lit::Material material() {
    return {.diffuse = {0.9f, 0.9f, 0.85f}};
}

} // namespace floor_light
