// The scene of 18_ambient_map, shared with its test: 16's tiles, light and material.
#pragma once

#include "../16_normal_mapping/scene.hpp"
