#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(location = LIT_LOC_POSITION) in vec3 position;
layout(location = LIT_LOC_NORMAL) in vec3 normal;
layout(push_constant) uniform Push { Draw draw; };

// The lit colour of this vertex; the fragment shader decides whether it is blended.
layout(location = 0) out vec3 v_color;

void main() {
    // docs:begin per-vertex
    // The equation runs once per vertex, at the vertex, with the vertex's normal. Colours are
    // not clamped here: the colour target clamps what reaches it.
    vec3 P = vec3(draw.model * vec4(position, 1.0));
    vec3 N = normalize(mat3(draw.model) * normal);
    v_color = lighting(scene, P, N);
    // docs:end per-vertex
    gl_Position = draw.mvp * vec4(position, 1.0);
}
