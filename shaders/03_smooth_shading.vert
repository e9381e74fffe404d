#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(location = LIT_LOC_POSITION) in vec3 position;
layout(location = LIT_LOC_COLOR) in vec4 color;
layout(push_constant) uniform Push { Draw draw; };

// Whether this is blended or not is decided by the fragment shader's input qualifier.
layout(location = 0) out vec3 v_color;

void main() {
    v_color = color.rgb;
    gl_Position = draw.mvp * vec4(position, 1.0);
}
