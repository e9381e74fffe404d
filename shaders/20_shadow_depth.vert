#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(location = LIT_LOC_POSITION) in vec3 position;
layout(push_constant) uniform Push { Draw draw; };

// docs:begin depth-pass
// The depth pass only needs where each vertex lands in the light's view: draw.mvp is the
// light's view-projection times the model matrix. No fragment shader runs; the rasterizer
// writes the (biased) depth of the nearest surface into the shadow map.
void main() {
    gl_Position = draw.mvp * vec4(position, 1.0);
}
// docs:end depth-pass
