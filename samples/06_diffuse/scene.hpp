// The scene of 06_diffuse, shared with its test: 04's sphere, light and material.
#pragma once

#include "../04_lighting_components/scene.hpp"
