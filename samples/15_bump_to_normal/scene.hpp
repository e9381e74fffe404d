// What 15_bump_to_normal and its test share: the default height map and strength.
#pragma once

#include <string>

namespace bump_to_normal {

inline const std::string kDefaultHeightMap = "textures/tiles_height.png"; // under asset_dir()
inline constexpr float kDefaultStrength = 4.0f;

} // namespace bump_to_normal
