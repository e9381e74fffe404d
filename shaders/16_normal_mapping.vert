#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(location = LIT_LOC_POSITION) in vec3 position;
layout(location = LIT_LOC_NORMAL) in vec3 normal;
layout(location = LIT_LOC_UV) in vec2 uv;
layout(location = LIT_LOC_TANGENT) in vec4 tangent;
layout(push_constant) uniform Push { Draw draw; };

// World space, as for the plain lighting samples, plus the texture coordinates and the tangent
// (xyz turned with the rigid model matrix like the normal; w, the handedness, unchanged).
layout(location = 0) out vec3 v_position;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec2 v_uv;
layout(location = 3) out vec4 v_tangent;

void main() {
    v_position = vec3(draw.model * vec4(position, 1.0));
    v_normal = mat3(draw.model) * normal;
    v_uv = uv;
    v_tangent = vec4(mat3(draw.model) * tangent.xyz, tangent.w);
    gl_Position = draw.mvp * vec4(position, 1.0);
}
