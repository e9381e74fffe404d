// The scene of 16_normal_mapping, shared with its test and the base of 17 and 18: a square of
// tiles seen from above at an angle, one point light whose highlight falls on it, and the maps.
#pragma once

#include "camera.hpp"
#include "lighting.hpp"
#include "mesh.hpp"
#include "texture.hpp"

#include <cmath>
#include <string>

namespace maps {

inline lit::OrbitCamera camera() {
    return {.yaw = 0.3f, .pitch = 0.85f, .distance = 3.4f, .min_pitch = lit::kAboveTheFloor};
}

// A square of two quads in the XZ plane (normal +Y, side 2), v running along +z. The left
// half shows the left half of each map (u = 0 to 0.5 along +x); the right half shows the same
// texels mirrored (u = 0.5 back to 0), as symmetric models reuse one half of their texture.
// There the tangent, the direction of increasing u, is -x, and the handedness w = -1 keeps the
// bitangent cross(N, T) * w pointing up the image (-z) on both halves.
inline lit::MeshData plane() {
    lit::MeshData mesh;
    for (float side : {-1.0f, 1.0f}) {
        const uint32_t first = uint32_t(mesh.vertices.size());
        for (float z : {-1.0f, 1.0f})
            for (float x : {0.0f, side}) {
                lit::Vertex v;
                v.position = {x, 0.0f, z};
                v.normal = {0, 1, 0};
                v.uv = {0.5f - 0.5f * std::abs(x), 0.5f * (z + 1.0f)};
                v.tangent = {-side, 0, 0, -side};
                mesh.vertices.push_back(v);
            }
        // Counter-clockwise seen from above (+Y) on either side.
        const uint32_t a = first, b = first + 1, c = first + 2, d = first + 3;
        if (side < 0)
            mesh.indices.insert(mesh.indices.end(), {a, d, c, a, b, d});
        else
            mesh.indices.insert(mesh.indices.end(), {a, c, d, a, d, b});
    }
    return mesh;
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
