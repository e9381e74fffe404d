// The scene of 10_full_lighting, shared with its test: 08's sphere on a floor, light and
// material.
#pragma once

#include "../08_ambient_diffuse/scene.hpp"
