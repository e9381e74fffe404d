#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main() {
    vec3 N = normalize(v_normal);
    vec3 L = normalize(scene.light_position.xyz - v_position);
    float d = distance(scene.light_position.xyz, v_position);

    // docs:begin together
    // Ambient light is everywhere at once, so distance does not weaken it: only the diffuse
    // light from the source is attenuated.
    vec3 ambient = scene.terms.x * ambient_term(scene.light_ambient.rgb,
                                                scene.material_ambient.rgb);
    vec3 diffuse = scene.terms.y * diffuse_term(N, L, scene.light_diffuse.rgb,
                                                scene.material_diffuse.rgb);
    vec3 color = ambient + attenuation(d, scene.attenuation.xyz) * diffuse;
    // docs:end together
    out_color = vec4(color, 1.0);
}
