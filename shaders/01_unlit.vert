#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(location = LIT_LOC_POSITION) in vec3 position;
layout(push_constant) uniform Push { Draw draw; };

void main() {
    gl_Position = draw.mvp * vec4(position, 1.0);
}
