#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
// Which panel this pipeline draws: 0 ambient, 1 diffuse, 2 specular, 3 the sum.
layout(constant_id = 0) const int kPanel = 3;

layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main() {
    // Interpolation shortens the normal between vertices: make it a unit vector again.
    vec3 N = normalize(v_normal);
    vec3 L = normalize(scene.light_position.xyz - v_position);
    vec3 V = normalize(scene.eye.xyz - v_position);

    // docs:begin components
    vec3 ambient = scene.terms.x * ambient_term(scene.light_ambient.rgb,
                                                scene.material_ambient.rgb);
    vec3 diffuse = scene.terms.y * diffuse_term(N, L, scene.light_diffuse.rgb,
                                                scene.material_diffuse.rgb);
    vec3 specular = scene.terms.z * specular_term(N, L, V, scene.light_specular.rgb,
                                                  scene.material_specular.rgb,
                                                  scene.material_specular.w);
    vec3 color = kPanel == 0 ? ambient
               : kPanel == 1 ? diffuse
               : kPanel == 2 ? specular
                             : ambient + diffuse + specular;
    // docs:end components
    out_color = vec4(color, 1.0);
}
