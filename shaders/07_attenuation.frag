#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(location = 0) in vec3 v_position;
layout(location = 0) out vec4 out_color;

void main() {
    // docs:begin attenuated
    // d: from this point of the floor to the light. The light's colour arrives scaled by the
    // factor alone; no normal is involved.
    float d = distance(scene.light_position.xyz, v_position);
    vec3 color = attenuation(d, scene.attenuation.xyz) * scene.light_diffuse.rgb *
                 scene.material_diffuse.rgb;
    // docs:end attenuated
    out_color = vec4(color, 1.0);
}
