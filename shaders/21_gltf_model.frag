#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "maps.h"
#include "model.h"
#include "lighting.glsl"
#include "normal_mapping.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_COLOR_MAP) uniform sampler2D base_color_map;
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_NORMAL_MAP) uniform sampler2D normal_map;
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_SPECULAR_MAP) uniform sampler2D
    metallic_roughness_map;
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_AMBIENT_MAP) uniform sampler2D occlusion_map;
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_MODEL_MATERIAL) uniform MaterialBlock {
    ModelMaterial material;
};
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 3) in vec4 v_tangent;
layout(location = 0) out vec4 out_color;

void main() {
    // docs:begin normal
    // glTF scales the decoded normal's x and y by normalTexture.scale; re-encoding the scaled
    // normal lets 16's mapped_normal() apply the tangent frame unchanged. A scale of 0 (no
    // normal map, or the map switched off) leaves n along +z (a normal map's z is positive),
    // which mapped_normal() normalises to the geometric normal.
    const float scale = material.factors.z * material.use_maps.x;
    vec3 n = (texture(normal_map, v_uv).rgb * 2.0 - 1.0) * vec3(scale, scale, 1.0);
    vec3 N = mapped_normal(normalize(v_normal), v_tangent, n * 0.5 + 0.5, false);
    // docs:end normal
    // docs:begin materials
    // Base colour: the surface's colour, its ambient and diffuse material per texel.
    vec3 base = texture(base_color_map, v_uv).rgb * material.base_color.rgb;
    // Roughness (green) as the specular map: a smooth texel has all of specular_material, a
    // fully rough one none. Blinn-Phong has no metals, so metalness (blue) is not used.
    float roughness = material.factors.x * mix(1.0, texture(metallic_roughness_map, v_uv).g,
                                               material.use_maps.y);
    vec3 shine = vec3(1.0 - roughness);
    // Occlusion (red) as the ambient map, weakened by glTF's strength: 1 + s (texel - 1).
    float occlusion = 1.0 + material.factors.w * material.use_maps.z *
                                (texture(occlusion_map, v_uv).r - 1.0);
    out_color = vec4(lighting_with_maps(scene, v_position, N, occlusion * base, base, shine), 1.0);
    // docs:end materials
}
