#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(location = LIT_LOC_POSITION) in vec3 position;
layout(location = LIT_LOC_NORMAL) in vec3 normal;
layout(location = LIT_LOC_UV) in vec2 uv;
layout(push_constant) uniform Push { Draw draw; };

// docs:begin uv
// The texture coordinates travel with the vertex, like its position and normal; the rasterizer
// interpolates them (perspective-correct) to every pixel.
layout(location = 0) out vec3 v_position;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec2 v_uv;

void main() {
    v_position = vec3(draw.model * vec4(position, 1.0));
    v_normal = mat3(draw.model) * normal;
    v_uv = uv;
    gl_Position = draw.mvp * vec4(position, 1.0);
}
// docs:end uv
