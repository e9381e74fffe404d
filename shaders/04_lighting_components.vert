#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(location = LIT_LOC_POSITION) in vec3 position;
layout(location = LIT_LOC_NORMAL) in vec3 normal;
layout(push_constant) uniform Push { Draw draw; };

// docs:begin world-space
// Lighting happens in world space, where the light and the eye are: the fragment shader gets
// the surface point and its normal there, interpolated across each triangle. The model matrix
// is a rigid transform, so it turns normals as it turns positions (no inverse transpose).
layout(location = 0) out vec3 v_position;
layout(location = 1) out vec3 v_normal;

void main() {
    v_position = vec3(draw.model * vec4(position, 1.0));
    v_normal = mat3(draw.model) * normal;
    gl_Position = draw.mvp * vec4(position, 1.0);
}
// docs:end world-space
