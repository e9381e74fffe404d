#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(set = LIT_SET_SAMPLE, binding = 0) uniform sampler2D floor_map;
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 0) out vec4 out_color;

void main() {
    // docs:begin baked
    // Nothing here asks whether the sphere blocks the light: lighting() sees only this point,
    // its normal and the light. The shadow comes with the texel, painted in for where the light
    // was when the texture was made, wherever the light is now.
    vec3 texel = texture(floor_map, v_uv).rgb;
    vec3 color = texel * lighting(scene, v_position, normalize(v_normal));
    // docs:end baked
    out_color = vec4(color, 1.0);
}
