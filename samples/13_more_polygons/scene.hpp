// The scene of 13_more_polygons, shared with its test: 04's sphere, light and material, lit per
// vertex, at a range of tessellations.
#pragma once

#include "../04_lighting_components/scene.hpp"

#include <array>

namespace more_polygons {

// The tessellations the sample has: `segments` around the equator, half as many rings.
inline constexpr std::array<int, 7> kSegments{4, 8, 16, 32, 64, 128, 256};
// The default frame: five of them side by side, coarse to fine.
inline constexpr std::array<int, 5> kPanels{8, 16, 32, 64, 256};
inline constexpr VkExtent2D kSize{1250, 250};

inline lit::MeshData sphere(int segments) {
    return lit::make_sphere(1.0f, uint32_t(segments), uint32_t(segments / 2));
}

// `--set segments=N` picks the finest tessellation the sample has with at most N segments
// (0: the panels).
inline int tessellation(int requested) {
    int best = kSegments.front();
    for (int s : kSegments)
        if (s <= requested)
            best = s;
    return best;
}

} // namespace more_polygons
