#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(set = LIT_SET_SAMPLE, binding = 0) uniform sampler2D image;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 out_color;

void main() {
    out_color = vec4(texture(image, v_uv).rgb, 1.0);
}
