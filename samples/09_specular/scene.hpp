// The scene of 09_specular, shared with its test: 04's sphere, light and material.
#pragma once

#include "../04_lighting_components/scene.hpp"
