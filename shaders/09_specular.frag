#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main() {
    // docs:begin specular
    // V: from this point to the eye, which the framework puts in scene.eye every frame.
    vec3 N = normalize(v_normal);
    vec3 L = normalize(scene.light_position.xyz - v_position);
    vec3 V = normalize(scene.eye.xyz - v_position);
    vec3 color = scene.terms.z * specular_term(N, L, V, scene.light_specular.rgb,
                                               scene.material_specular.rgb,
                                               scene.material_specular.w);
    // docs:end specular
    out_color = vec4(color, 1.0);
}
