#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "maps.h"
#include "lighting.glsl"
#include "normal_mapping.glsl"

// 1: the specular map scales the specular term; 0: it is ignored (specular everywhere).
layout(constant_id = 0) const int kSpecularMap = 1;

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_COLOR_MAP) uniform sampler2D color_map;
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_NORMAL_MAP) uniform sampler2D normal_map;
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_SPECULAR_MAP) uniform sampler2D specular_map;
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 3) in vec4 v_tangent;
layout(location = 0) out vec4 out_color;

void main() {
    vec3 N = mapped_normal(normalize(v_normal), v_tangent, texture(normal_map, v_uv).rgb, false);
    vec3 color = texture(color_map, v_uv).rgb;
    // docs:begin specular
    // specular_material per texel: the map says how much of it each texel has (glaze 1, grout
    // 0), so the highlight appears only where the surface is shiny.
    vec3 shine = kSpecularMap != 0 ? texture(specular_map, v_uv).rrr : vec3(1.0);
    out_color = vec4(lighting_with_maps(scene, v_position, N, color, color, shine), 1.0);
    // docs:end specular
}
