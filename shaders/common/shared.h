// Definitions shared by C++ and GLSL: vertex attribute locations, descriptor bindings and the
// layouts of the uniform and push-constant blocks. One file, so the two sides cannot disagree.
//
// Every member is a vec4 or mat4, so std140 (GLSL) and C++ agree on the layout without padding.
#ifndef LIT_SHARED_H
#define LIT_SHARED_H

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace lit::gpu {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
#endif

// Vertex attribute locations of lit::Vertex (framework/mesh.hpp).
#define LIT_LOC_POSITION 0
#define LIT_LOC_NORMAL 1
#define LIT_LOC_UV 2
#define LIT_LOC_TANGENT 3
#define LIT_LOC_COLOR 4

// Set 0 is the frame's Scene block, bound by the framework for every pipeline.
#define LIT_SET_SCENE 0
#define LIT_BINDING_SCENE 0
// Set 1 belongs to the sample (textures, its own uniforms).
#define LIT_SET_SAMPLE 1

// Per-draw transforms, as push constants (128 bytes, the minimum every device guarantees).
struct Draw {
    mat4 mvp;   // object -> clip
    mat4 model; // object -> world (rigid, so it also transforms normals)
};

// The lecture's one light and one material, plus the camera, per frame.
struct Scene {
    vec4 eye;               // xyz: camera position in world space
    vec4 light_position;    // w = 1: a point light at xyz; w = 0: towards xyz, at infinity
    vec4 light_ambient;     // ambient_light (rgb)
    vec4 light_diffuse;     // diffuse_light (rgb)
    vec4 light_specular;    // specular_light (rgb)
    vec4 attenuation;       // x = kc, y = kl, z = kq
    vec4 material_ambient;  // ambient_material (rgb)
    vec4 material_diffuse;  // diffuse_material (rgb)
    vec4 material_specular; // specular_material (rgb), w = shininess
    vec4 terms;             // x, y, z: ambient, diffuse, specular switched on (1) or off (0)
    vec4 time;              // x: seconds since start (fixed by --time when reproducible)
};

#ifdef __cplusplus
} // namespace lit::gpu
#endif

#endif
