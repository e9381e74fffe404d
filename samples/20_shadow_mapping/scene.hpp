// The scene of 20_shadow_mapping, shared with its test: a cube and a sphere on a floor under one
// point light, and the light's view of it, the frustum of the shadow map.
#pragma once

#include "camera.hpp"
#include "lighting.hpp"
#include "mesh.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

namespace shadows {

// The eye keeps min_distance from the target: far enough to stay out of the cube and the
// sphere, which lie up to about 2 units from it.
inline lit::OrbitCamera camera() {
    return {.target = {0.0f, 0.4f, 0.0f},
            .yaw = 0.35f,
            .pitch = 0.55f,
            .distance = 8.5f,
            .min_distance = 2.2f,
            .min_pitch = lit::kAboveTheFloor};
}

inline constexpr float kFloorHalf = 3.0f;

struct Object {
    lit::MeshData mesh;
    glm::mat4 model;
};

// Floor first; the cube rests on it (where too much bias detaches its shadow: peter-panning),
// the sphere floats above it.
inline std::vector<Object> objects() {
    return {{lit::make_plane(kFloorHalf), glm::mat4(1.0f)},
            {lit::make_cube(0.6f), glm::translate(glm::mat4(1.0f), {-0.9f, 0.6f, -0.4f})},
            {lit::make_sphere(0.6f, 32, 16), glm::translate(glm::mat4(1.0f), {1.0f, 1.3f, 0.5f})}};
}

// High, in front and to the right: both shadows fall across the floor towards the back left.
inline lit::PointLight light() {
    return {.position = {2.5f, 5.0f, 2.0f},
            .ambient = glm::vec3(0.25f),
            .diffuse = glm::vec3(1.0f),
            .specular = glm::vec3(0.6f)};
}

inline lit::Material material() {
    return {.ambient = {0.75f, 0.7f, 0.6f},
            .diffuse = {0.75f, 0.7f, 0.6f},
            .specular = glm::vec3(0.5f),
            .shininess = 24.0f};
}

// The light's view and projection: from the light towards the floor's centre, wide enough to
// hold the sphere around the whole floor, near and far planes hugging it (the closer they are,
// the more of the depth range the scene gets). A light inside that sphere has the scene all
// round it, and what lies nearer than its near plane is missing from the map: the plane comes to
// a hundredth of a unit, which a 32-bit float depth resolves (at 0.1, a light just above the
// floor's centre lost the part of the cube level with it, and the far end of its shadow was lit).
inline glm::mat4 light_view_proj(glm::vec3 light) {
    const float radius = kFloorHalf * std::sqrt(2.0f) + 0.5f;
    const float d = glm::length(light);
    const float half_angle = d > radius ? std::asin(radius / d) : 1.4f;
    // A light at the centre itself has no direction towards it: it looks straight down.
    const glm::vec3 at = d > 1e-4f ? glm::vec3(0.0f) : light - glm::vec3(0, 1, 0);
    const glm::vec3 up =
        std::abs(glm::normalize(light - at).y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    const glm::mat4 view = glm::lookAt(light, at, up);
    const glm::mat4 proj =
        glm::perspective(2.0f * half_angle, 1.0f, std::max(d - radius, 0.01f), d + radius);
    return proj * view;
}

// Parameter defaults. The acne-free point of a plane: a sample of the map is taken up to half a
// texel from where the depth pass evaluated the depth, and PCF reaches r texels further, so a
// surface sloped by m (depth per texel) needs a bias of about (2r + 1) m: slope factor 2r + 1.
// That clears the floor. Where two faces meet (the cube's edges, the sphere's facets) a PCF tap
// reads across the edge into the other face's depths, which the bias of the face the pixel is
// on does not cover: at radius 1 this view needs a slope factor of 7 before the last speck of
// acne on the cube and the sphere goes (3 leaves about 60 pixels on each at 480x360); 8 for a
// margin. The constant bias is a few units of the format's resolution for rounding.
inline constexpr int kMapSize = 1024, kMaxMapSize = 2048;
inline constexpr int kPcfRadius = 1;
inline constexpr float kBiasConstant = 4.0f;
inline constexpr float kBiasSlope = 8.0f;

inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

} // namespace shadows
