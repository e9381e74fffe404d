// The material block of 21_gltf_model, shared by C++ and GLSL like shared.h: a glTF material's
// factors, which scale its maps' texels (or stand alone where the model has no map).
#ifndef LIT_MODEL_H
#define LIT_MODEL_H

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace lit::gpu {
using vec4 = glm::vec4;
#endif

// Set 1 of 21_gltf_model, one per material: its four maps (the LIT_BINDING_*_MAP bindings of
// maps.h: base colour, normal, metallic-roughness as the specular map, occlusion as the ambient
// map) and this block.
#define LIT_BINDING_MODEL_MATERIAL 4

struct ModelMaterial {
    vec4 base_color; // baseColorFactor (rgb; alpha unused: the suite draws opaque surfaces)
    // x: roughnessFactor, y: metallicFactor (unused by Blinn-Phong), z: normalTexture.scale,
    // w: occlusionTexture.strength
    vec4 factors;
    // 1 where the map is used, 0 where the sample's switch ignores it: x normal, y
    // metallic-roughness, z occlusion
    vec4 use_maps;
};

#ifdef __cplusplus
} // namespace lit::gpu
#endif

#endif
