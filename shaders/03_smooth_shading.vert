#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(location = LIT_LOC_POSITION) in vec3 position;
layout(location = LIT_LOC_COLOR) in vec4 color;
layout(push_constant) uniform Push { Draw draw; };

// docs:begin smooth-out
// No qualifier means `smooth`: each fragment gets the perspective-correct blend of the
// triangle's three vertex colours.
layout(location = 0) out vec3 v_color;
// docs:end smooth-out

void main() {
    v_color = color.rgb;
    gl_Position = draw.mvp * vec4(position, 1.0);
}
