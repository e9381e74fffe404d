// The shadow map's uniform block (20_shadow_mapping), shared by C++ and GLSL like shared.h.
#ifndef LIT_SHADOW_H
#define LIT_SHADOW_H

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace lit::gpu {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
#endif

// Set 1 of 20_shadow_mapping: the depth the light sees, and how to read it.
#define LIT_BINDING_SHADOW_MAP 0
#define LIT_BINDING_SHADOW 1

struct Shadow {
    mat4 light_view_proj; // world -> the light's clip space (the depth pass's transform)
    // x: PCF kernel radius in texels (0: one tap); y: the side of the square of the map the
    // depth pass rendered, in texels; z: the side of the whole image, in texels
    vec4 params;
};

#ifdef __cplusplus
} // namespace lit::gpu
#endif

#endif
