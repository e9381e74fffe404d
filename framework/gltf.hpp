// glTF 2.0 models (.gltf with external or embedded buffers, and .glb) as the suite's meshes,
// with their materials' texture references. tinygltf is confined to gltf.cpp.
#pragma once

#include "camera.hpp"
#include "image_io.hpp"
#include "mesh.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lit {

// A glTF metallic-roughness material. Texture fields index ModelData::images; -1 means none,
// and the factor alone applies.
struct MaterialData {
    std::string name;
    glm::vec4 base_color{1.0f};
    float metallic = 1.0f;
    float roughness = 1.0f;
    float normal_scale = 1.0f;
    float occlusion_strength = 1.0f;
    int base_color_texture = -1;
    int metallic_roughness_texture = -1;
    int normal_texture = -1;
    int occlusion_texture = -1;
};

// One triangle primitive with its node transforms applied: positions and normals in model space.
struct ModelPart {
    MeshData mesh;
    int material = -1; // index into ModelData::materials, -1: the default material
};

struct ModelData {
    std::vector<ModelPart> parts;
    std::vector<MaterialData> materials;
    // Decoded images; empty where the file an image refers to is missing (its maps then fall
    // back to their factors, and `warnings` says so).
    std::vector<std::optional<ImageData>> images;
    glm::vec3 bounds_min{0.0f}, bounds_max{0.0f};
    // What the file lacked and the loader made up: flat normals where normals were missing,
    // generated tangents, zero texture coordinates; missing textures; skipped primitives. Each
    // once, however many primitives it applies to.
    std::vector<std::string> warnings;
    // Of those, the ones about its shape and normals, which are all a sample that draws the
    // geometry with no maps (10's and 13's --model) has to say.
    std::vector<std::string> geometry_warnings;
};

// Loads the default scene of a .gltf or .glb file. Throws Error naming the file and the problem
// (missing or unreadable, truncated, malformed JSON, another glTF version, a missing buffer, an
// index past the end of its list, more vertices and indices than 1 GiB holds, no triangles with
// an area, positions that are not finite numbers or lie more than 1e9 from the origin, too far
// to frame and light). Without `images` the images are neither decoded nor reported on (`images`
// stays empty): for a sample that lights a model's geometry with a material of its own.
ModelData load_gltf(const std::filesystem::path& path, bool images = true);

// All triangles of a loaded model as one mesh (materials aside), moved and uniformly scaled so
// that its bounding box is centred at the origin with half a diagonal of `radius`: the box, and
// so the model, fits in the sphere of that radius. How a sample shows any model given by
// --model in place of its own object, once it has reported the model's warnings.
MeshData fitted_mesh(const ModelData& model, float radius = 1.0f);

// `camera`'s direction and field of view, turned on the unit sphere at the origin from the
// distance where the sphere just fills the frame's height, or its width if narrower
// (tan(fov_y / 2) = 1 / distance), as glmark2 frames its models: the view of a fitted --model,
// free to orbit below it.
OrbitCamera unit_sphere_view(OrbitCamera camera);

// A material to save with a mesh: its factors (texture indices ignored) and its maps as image
// files; an empty path means no map.
struct MaterialFiles {
    MaterialData factors;
    std::filesystem::path base_color, metallic_roughness, normal, occlusion;
};

// Writes `mesh` as a .gltf or .glb, by extension: positions, normals, UVs, tangents and indices,
// and `material` when given. A .gltf without a material embeds its buffer; with one, it refers
// to <stem>.bin beside it and to the map files by their paths relative to it (they must be in
// or below its directory). A .glb embeds everything, the maps' file bytes included.
void save_gltf(const std::filesystem::path& path, const MeshData& mesh, const std::string& name,
               const MaterialFiles* material = nullptr);

// Per-vertex tangents from UV derivatives, orthogonalised against the normal (Gram-Schmidt), with
// the handedness in w as lit::Vertex::tangent defines it.
void generate_tangents(MeshData& mesh);

} // namespace lit
