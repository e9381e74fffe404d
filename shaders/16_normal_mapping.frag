#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "maps.h"
#include "lighting.glsl"
#include "normal_mapping.glsl"

// Which normal this pipeline lights with (maps::Normals): 0 the geometric one, 1 the normal
// map's with green up, 2 with green down.
layout(constant_id = 0) const int kNormals = 1;

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_COLOR_MAP) uniform sampler2D color_map;
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_NORMAL_MAP) uniform sampler2D normal_map;
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 3) in vec4 v_tangent;
layout(location = 0) out vec4 out_color;

void main() {
    // docs:begin normal
    // The geometric normal, replaced by the map's where normal mapping is on: everything after
    // this line is the lecture's equation, unchanged.
    vec3 N = normalize(v_normal);
    if (kNormals != 0)
        N = mapped_normal(N, v_tangent, texture(normal_map, v_uv).rgb, kNormals == 2);
    // docs:end normal
    // The colour map is the surface's colour: its ambient and diffuse material per texel.
    vec3 color = texture(color_map, v_uv).rgb;
    out_color = vec4(lighting_with_maps(scene, v_position, N, color, color, vec3(1.0)), 1.0);
}
