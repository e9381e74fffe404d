// The scene of 16_normal_mapping, shared with its test and the base of 17 and 18: a square of
// tiles seen from above at an angle, one point light whose highlight falls on it, and the maps.
#pragma once

#include "camera.hpp"
#include "lighting.hpp"
#include "mesh.hpp"
#include "texture.hpp"

#include <string>

namespace maps {

inline lit::OrbitCamera camera() {
    return {.yaw = 0.3f, .pitch = 0.85f, .distance = 3.4f};
}

// One quad: its UVs span each map once, its tangent is +x (increasing u).
inline lit::MeshData plane() {
    return lit::make_plane(1.0f);
}

// Above the far left of the square: the highlight (the mirror image of the light seen from the
// eye) lies near its middle, on tiles and grout alike.
inline lit::PointLight light() {
    return {.position = {-0.5f, 1.2f, -0.4f},
            .ambient = glm::vec3(0.3f),
            .diffuse = glm::vec3(1.0f),
            .specular = glm::vec3(1.0f)};
}

// The colour map is the diffuse material per texel, so diffuse_material is white here.
inline lit::Material material() {
    return {.ambient = glm::vec3(0.9f),
            .diffuse = glm::vec3(1.0f),
            .specular = glm::vec3(0.6f),
            .shininess = 24.0f};
}

// Under asset_dir().
inline const std::string kColorMap = "textures/tiles_color.png";
inline const std::string kHeightMap = "textures/tiles_height.png";
inline const std::string kSpecularMap = "textures/tiles_specular.png";
inline const std::string kAmbientMap = "textures/tiles_ambient.png";

inline constexpr float kStrength = 4.0f; // as 15_bump_to_normal's default
// The colour, specular and ambient maps are sampled with mip levels; the computed normal map
// has only level 0.
inline const lit::SamplerDesc kNormalSampler{.use_mipmaps = false};

// Which normal a pipeline lights with: the fragment shaders' constant_id 0.
enum Normals : int32_t { Geometric = 0, GreenUp = 1, GreenDown = 2 };

} // namespace maps
