#version 460
// A height map's tangent-space normal map: central differences of the heights, clamped at the
// image's edges, encoded as n / 2 + 0.5 (in 16-bit floats, lit::kNormalMapFormat, so that 0.5
// is exact).

#extension GL_GOOGLE_include_directive : require
#include "maps.h"

layout(local_size_x = LIT_NORMAL_MAP_GROUP, local_size_y = LIT_NORMAL_MAP_GROUP) in;
layout(set = 0, binding = 0) uniform sampler2D height_map;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D normal_map;
layout(push_constant) uniform Push { float strength; };

// Height at a texel; outside the image, the nearest edge texel's (clamp to edge).
float height(ivec2 p) {
    return texelFetch(height_map, clamp(p, ivec2(0), textureSize(height_map, 0) - 1), 0).r;
}

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(normal_map))))
        return;
    // docs:begin normal
    // Slope per texel along the image's x (u) and its rows (v, running down the image).
    const float du = 0.5 * (height(p + ivec2(1, 0)) - height(p - ivec2(1, 0)));
    const float dv = 0.5 * (height(p + ivec2(0, 1)) - height(p - ivec2(0, 1)));
    // The surface (u, v, strength * h) has normal (-strength du, -strength dv, 1) in (u, v, h)
    // coordinates; the map's +y points up the image, against v, so its y is +strength dv.
    const vec3 n = normalize(vec3(-strength * du, strength * dv, 1.0));
    imageStore(normal_map, p, vec4(n * 0.5 + 0.5, 1.0));
    // docs:end normal
}
