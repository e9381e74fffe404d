#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(location = LIT_LOC_POSITION) in vec3 position;
layout(push_constant) uniform Push { Draw draw; };

// The factor needs only where the surface point is, in world space with the light.
layout(location = 0) out vec3 v_position;

void main() {
    v_position = vec3(draw.model * vec4(position, 1.0));
    gl_Position = draw.mvp * vec4(position, 1.0);
}
