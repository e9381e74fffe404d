#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "maps.h"
#include "lighting.glsl"
#include "normal_mapping.glsl"

// 1: the ambient map scales the ambient term; 0: it is ignored (the same ambient everywhere).
layout(constant_id = 0) const int kAmbientMap = 1;

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_COLOR_MAP) uniform sampler2D color_map;
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_NORMAL_MAP) uniform sampler2D normal_map;
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_SPECULAR_MAP) uniform sampler2D specular_map;
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_AMBIENT_MAP) uniform sampler2D ambient_map;
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 3) in vec4 v_tangent;
layout(location = 0) out vec4 out_color;

void main() {
    vec3 N = mapped_normal(normalize(v_normal), v_tangent, texture(normal_map, v_uv).rgb, false);
    vec3 color = texture(color_map, v_uv).rgb;
    vec3 shine = texture(specular_map, v_uv).rrr;
    // docs:begin ambient
    // ambient_material per texel: how much of the light scattered around the scene reaches
    // each texel (less deep in the grout), which no direction-free ambient term can know.
    vec3 exposure = kAmbientMap != 0 ? texture(ambient_map, v_uv).rrr : vec3(1.0);
    out_color = vec4(lighting_with_maps(scene, v_position, N, exposure * color, color, shine), 1.0);
    // docs:end ambient
}
