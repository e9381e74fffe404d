#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(location = LIT_LOC_POSITION) in vec3 position;
layout(location = LIT_LOC_NORMAL) in vec3 normal;
layout(push_constant) uniform Push { Draw draw; };

// The lit colour of this vertex, blended across the triangle by the fragment stage.
layout(location = 0) out vec3 v_color;

void main() {
    // docs:begin per-vertex
    // The equation is sampled only here, at the vertices: between them the rasterizer can only
    // blend. A highlight narrower than the spacing of the vertices falls between them, or is
    // smeared over a whole triangle when it lands on one; more vertices sample it finer.
    vec3 P = vec3(draw.model * vec4(position, 1.0));
    vec3 N = normalize(mat3(draw.model) * normal);
    v_color = lighting(scene, P, N);
    // docs:end per-vertex
    gl_Position = draw.mvp * vec4(position, 1.0);
}
