#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(set = LIT_SET_SAMPLE, binding = 0) uniform sampler2D color_map;
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 0) out vec4 out_color;

void main() {
    // docs:begin modulate
    // texture() picks the mip level from how fast v_uv changes between neighbouring pixels,
    // then filters as the sampler says. The texel is the surface's colour: it scales the whole
    // lit colour, so shadowed texels stay dark and lit ones show their true colour.
    vec3 texel = texture(color_map, v_uv).rgb;
    vec3 color = texel * lighting(scene, v_position, normalize(v_normal));
    // docs:end modulate
    out_color = vec4(color, 1.0);
}
