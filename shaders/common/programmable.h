// The uniform block of 19_programmable_lighting's own equations, shared by C++ and GLSL like
// shared.h.
#ifndef LIT_PROGRAMMABLE_H
#define LIT_PROGRAMMABLE_H

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace lit::gpu {
using vec4 = glm::vec4;
#endif

#define LIT_BINDING_PROGRAMMABLE 0

// The equations 19's right panel can use, as style.x.
#define LIT_EQUATION_TOON 0
#define LIT_EQUATION_HALF_LAMBERT 1

struct Programmable {
    vec4 style; // x: which equation (LIT_EQUATION_*); y: toon bands
};

#ifdef __cplusplus
} // namespace lit::gpu
#endif

#endif
