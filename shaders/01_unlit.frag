#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(location = 0) out vec4 out_color;

void main() {
    // docs:begin unlit
    // One colour for the whole object: no normal, no light, nothing varies.
    out_color = vec4(scene.material_diffuse.rgb, 1.0);
    // docs:end unlit
}
