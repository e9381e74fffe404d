// The scene of 21_gltf_model, shared with its test: the bundled model, the camera fitted to a
// model's bounds, and a light and material placed relative to them.
#pragma once

#include "camera.hpp"
#include "lighting.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace model {

// Under asset_dir(): a .gltf with its buffer and four maps beside it.
inline const std::string kModel = "models/tiled_box.gltf";

// Each part (a primitive where a node places it) is drawn with buffers and descriptor sets of
// its own: a file of a hundred thousand small ones took a minute and gigabytes, and more
// allocations than some drivers allow.
inline constexpr size_t kMaxParts = 1024;

// The bounding sphere of the box [lo, hi]: the frame any model is placed in.
struct Frame {
    glm::vec3 centre;
    float radius;
};
inline Frame frame(glm::vec3 lo, glm::vec3 hi) {
    return {(lo + hi) * 0.5f, glm::length(hi - lo) * 0.5f};
}

// An orbit around the centre, far enough that the bounding sphere fits the vertical field of
// view with a margin, from above and to the right so that three sides of a box show. The depth
// range and the zoom's limits follow the size, so a model in millimetres or in kilometres is
// framed, and zoomed, alike.
inline lit::OrbitCamera camera(const Frame& f) {
    lit::OrbitCamera c{.target = f.centre, .yaw = 0.6f, .pitch = 0.45f};
    c.distance = f.radius / std::sin(c.fov_y / 2) * 1.1f;
    c.near_plane = c.distance * 0.02f;
    c.far_plane = c.distance * 20.0f;
    c.min_distance = f.radius + c.near_plane; // the eye stays outside the bounding sphere
    c.max_distance = c.distance * 12.5f;
    return c;
}

// Where the light is, in bounding radii from the centre (the sample's light_position): above,
// in front and to the left, so its highlight falls on the top and the front.
inline constexpr glm::vec3 kLightOffset{-0.6f, 1.8f, 1.5f};

inline glm::vec3 light_position(const Frame& f, glm::vec3 offset) {
    return f.centre + f.radius * offset;
}

inline lit::PointLight light(glm::vec3 position) {
    return {.position = position,
            .ambient = glm::vec3(0.3f),
            .diffuse = glm::vec3(1.0f),
            .specular = glm::vec3(1.0f)};
}

// The maps scale these per texel: base colour the ambient and diffuse materials (so they are
// white, or near it, here), occlusion the ambient material, 1 - roughness the specular material.
inline lit::Material material() {
    return {.ambient = glm::vec3(0.9f),
            .diffuse = glm::vec3(1.0f),
            .specular = glm::vec3(0.7f),
            .shininess = 32.0f};
}

} // namespace model
