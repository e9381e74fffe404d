// The scene of 04_lighting_components, shared with its test, and the base of the lighting
// samples after it: a smooth sphere under one point light, with the lecture's light and
// material quantities at their defaults.
#pragma once

#include "camera.hpp"
#include "lighting.hpp"
#include "mesh.hpp"

namespace lighting {

inline lit::OrbitCamera camera() {
    return {.yaw = 0.5f, .pitch = 0.35f, .distance = 3.6f};
}

// Fine enough that interpolated normals light it like a true sphere.
inline lit::MeshData sphere() {
    return lit::make_sphere(1.0f, 48, 24);
}

// Up and to the right of the viewer: the lit side, the highlight, the terminator and a crescent
// of the unlit side are all in view.
inline lit::PointLight light() {
    return {.position = {3.0f, 2.5f, 1.0f},
            .ambient = glm::vec3(0.2f),
            .diffuse = glm::vec3(1.0f),
            .specular = glm::vec3(1.0f)};
}

// Orange plastic: ambient and diffuse the object's colour, a white highlight.
inline lit::Material material() {
    return {.ambient = {0.85f, 0.35f, 0.2f},
            .diffuse = {0.85f, 0.35f, 0.2f},
            .specular = glm::vec3(0.9f),
            .shininess = 32.0f};
}

} // namespace lighting

namespace components {

// Panels, left to right: each term alone, then their sum.
enum Panel : int32_t { Ambient, Diffuse, Specular, Sum };
inline constexpr uint32_t kPanels = 4;
inline constexpr VkExtent2D kSize{1200, 300};

} // namespace components
