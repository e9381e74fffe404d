// Bindings of the texture maps in set 1 (LIT_SET_SAMPLE) of the samples that light with maps
// (16 onwards), and how their normal maps are computed, shared by C++ and GLSL.
#ifndef LIT_MAPS_H
#define LIT_MAPS_H

#define LIT_BINDING_COLOR_MAP 0    // the surface's colour: ambient and diffuse material per texel
#define LIT_BINDING_NORMAL_MAP 1   // tangent-space normals, map = n / 2 + 0.5
#define LIT_BINDING_SPECULAR_MAP 2 // how much of specular_material each texel has
#define LIT_BINDING_AMBIENT_MAP 3  // how much ambient light reaches each texel

// The side of 15_bump_to_normal.comp's workgroup, which computes those samples' normal maps.
#define LIT_NORMAL_MAP_GROUP 8

#endif
