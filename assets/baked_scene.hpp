// The scene whose shadow is painted into textures/floor_baked_shadow.png: a sphere resting on a
// floor, lit by a point light. Sample 14 draws the same sphere and floor, so the painted shadow
// is right exactly while its light stays here.
#pragma once

#include <glm/glm.hpp>

namespace baked {

inline constexpr float kFloorHalf = 2.0f; // floor: y = 0, x and z in +-kFloorHalf
inline constexpr glm::vec3 kSphereCentre{0.0f, 0.6f, 0.0f};
inline constexpr float kSphereRadius = 0.6f;
inline constexpr glm::vec3 kLight{-1.5f, 3.0f, 1.0f}; // where the light was when painted
inline constexpr float kShadowFactor = 0.35f;         // painted shadow: colour x this

} // namespace baked
