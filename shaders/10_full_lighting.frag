#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main() {
    // docs:begin full
    // The whole equation, evaluated for every pixel: lighting() in common/lighting.glsl adds
    // the ambient term to the attenuated diffuse and specular terms.
    vec3 color = lighting(scene, v_position, normalize(v_normal));
    // docs:end full
    out_color = vec4(color, 1.0);
}
