// The scene of 12_texture_mapping, shared with its test: a tiled floor seen at a grazing angle,
// so the texture is minified more and more towards the horizon and every mip level is used.
#pragma once

#include "camera.hpp"
#include "lighting.hpp"
#include "mesh.hpp"
#include "texture.hpp"

#include <string>

namespace texture_mapping {

inline const std::string kTiles = "textures/tiles_color.png"; // under asset_dir()
inline const std::string kChecker = "textures/uv_checker.png";

inline constexpr float kFloorHalf = 4.0f;
inline constexpr float kRepeat = 4.0f; // the texture repeats this often along each side

// Low over the floor: near the camera a texel covers several pixels, near the far edge many
// texels fall into one pixel.
inline lit::OrbitCamera camera() {
    return {.target = {0.0f, 0.0f, 0.5f},
            .yaw = 0.3f,
            .pitch = 0.28f,
            .distance = 3.8f,
            .min_pitch = lit::kAboveTheFloor};
}

// UVs beyond 1 repeat the texture (the sampler's REPEAT address mode).
inline lit::MeshData floor() {
    lit::MeshData mesh = lit::make_plane(kFloorHalf, 1);
    for (lit::Vertex& v : mesh.vertices)
        v.uv *= kRepeat;
    return mesh;
}

inline lit::PointLight light() {
    return {.position = {1.0f, 2.0f, 1.5f},
            .ambient = glm::vec3(0.25f),
            .diffuse = glm::vec3(1.0f),
            .specular = glm::vec3(1.0f)};
}

// White, so the texture alone gives the surface its colour; a faint highlight.
inline lit::Material material() {
    return {.ambient = glm::vec3(1.0f),
            .diffuse = glm::vec3(1.0f),
            .specular = glm::vec3(0.3f),
            .shininess = 16.0f};
}

// The `filter` parameter: how the texture is sampled.
enum Filter : int { Nearest, Bilinear, Trilinear };
inline constexpr int kFilters = 3;

inline lit::SamplerDesc sampler(int filter) {
    switch (filter) {
    case Nearest:
        return {.filter = VK_FILTER_NEAREST, .use_mipmaps = false};
    case Bilinear:
        return {.filter = VK_FILTER_LINEAR, .use_mipmaps = false};
    default:
        return {.filter = VK_FILTER_LINEAR, .mipmap = VK_SAMPLER_MIPMAP_MODE_LINEAR};
    }
}

} // namespace texture_mapping
