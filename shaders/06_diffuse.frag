#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main() {
    // docs:begin diffuse
    // N: the interpolated normal, made a unit vector again. L: from this point to the light.
    vec3 N = normalize(v_normal);
    vec3 L = normalize(scene.light_position.xyz - v_position);
    vec3 color = scene.terms.y * diffuse_term(N, L, scene.light_diffuse.rgb,
                                              scene.material_diffuse.rgb);
    // docs:end diffuse
    out_color = vec4(color, 1.0);
}
