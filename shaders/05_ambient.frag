#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(location = 0) out vec4 out_color;

void main() {
    // docs:begin ambient
    // No normal, no light direction, no surface position: every fragment gets the same colour.
    vec3 color = scene.terms.x * ambient_term(scene.light_ambient.rgb, scene.material_ambient.rgb);
    // docs:end ambient
    out_color = vec4(color, 1.0);
}
