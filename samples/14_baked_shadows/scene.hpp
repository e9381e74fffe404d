// The scene of 14_baked_shadows, shared with its test: assets/baked_scene.hpp's sphere on its
// floor, whose texture has the sphere's shadow painted in for one light position. The light
// circles the vertical axis through the sphere; at angle 0 it is where the shadow was painted.
#pragma once

#include "../../assets/baked_scene.hpp"
#include "camera.hpp"
#include "lighting.hpp"
#include "mesh.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <string>

namespace baked_shadows {

inline const std::string kFloorTexture = "textures/floor_baked_shadow.png"; // under asset_dir()

inline lit::OrbitCamera camera() {
    return {.target = {0.0f, 0.3f, 0.0f},
            .yaw = 0.35f,
            .pitch = 0.75f,
            .distance = 5.2f,
            .min_pitch = lit::kAboveTheFloor};
}

// The floor's UVs run from 0 to 1 along +X and +Z, as the texture was painted.
inline lit::MeshData floor() {
    return lit::make_plane(baked::kFloorHalf, 1);
}

inline lit::MeshData sphere() {
    return lit::make_sphere(baked::kSphereRadius, 48, 24);
}

inline glm::mat4 sphere_model() {
    return glm::translate(glm::mat4(1.0f), baked::kSphereCentre);
}

// The light at `degrees` around the vertical axis through the sphere from where the shadow was
// painted, and a further `degrees_per_second` x time when animated.
inline glm::vec3 light_position(float degrees, float degrees_per_second, float time) {
    const float a = glm::radians(degrees + degrees_per_second * time);
    const glm::vec3 p = baked::kLight - baked::kSphereCentre;
    return baked::kSphereCentre + glm::vec3(std::cos(a) * p.x + std::sin(a) * p.z, p.y,
                                            -std::sin(a) * p.x + std::cos(a) * p.z);
}

inline lit::PointLight light() {
    return {.position = baked::kLight,
            .ambient = glm::vec3(0.3f),
            .diffuse = glm::vec3(1.0f),
            .specular = glm::vec3(0.0f)};
}

// White: the floor's colour is its texture; the sphere is white plaster.
inline lit::Material material() {
    return {.ambient = glm::vec3(0.9f),
            .diffuse = glm::vec3(0.9f),
            .specular = glm::vec3(0.0f),
            .shininess = 32.0f};
}

} // namespace baked_shadows
