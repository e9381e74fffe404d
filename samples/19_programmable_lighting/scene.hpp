// The scene of 19_programmable_lighting, shared with its test: a deliberately coarse sphere
// under 04's light, in three panels.
#pragma once

#include "../04_lighting_components/scene.hpp"

namespace programmable {

using lighting::camera;

// Panels, left to right: the equation per vertex (Gouraud), the same equation per pixel, and
// an equation of the sample's own.
enum Panel : uint32_t { PerVertex, PerPixel, Custom };
inline constexpr uint32_t kPanels = 3;
inline constexpr VkExtent2D kSize{1200, 400};

// So coarse that the vertices miss the highlight between them.
inline lit::MeshData sphere() {
    return lit::make_sphere(1.0f, 12, 6);
}

inline constexpr int kToon = 0, kHalfLambert = 1; // as LIT_EQUATION_* in programmable.h
inline constexpr int kBands = 4;
inline constexpr int kMaxBands = 16;

} // namespace programmable
