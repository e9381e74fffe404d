#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "programmable.h"
#include "lighting.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_PROGRAMMABLE) uniform ProgrammableBlock {
    Programmable programmable;
};
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main() {
    vec3 P = v_position;
    vec3 N = normalize(v_normal);
    vec3 L = normalize(scene.light_position.xyz - P);
    vec3 V = normalize(scene.eye.xyz - P);
    float atten = attenuation(distance(scene.light_position.xyz, P), scene.attenuation.xyz);
    vec3 ambient = ambient_term(scene.light_ambient.rgb, scene.material_ambient.rgb);
    vec3 Ld = scene.light_diffuse.rgb * scene.material_diffuse.rgb;
    vec3 Ls = scene.light_specular.rgb * scene.material_specular.rgb;
    float shininess = scene.material_specular.w;
    vec3 color;
    if (int(programmable.style.x) == LIT_EQUATION_TOON) {
        // docs:begin toon
        // Cel (toon) shading: the diffuse cosine rounded up to one of `bands` levels, and the
        // highlight either fully on or off. A per-pixel step function: no fixed-function
        // state could make it.
        float bands = programmable.style.y;
        float NL = max(dot(N, L), 0.0);
        float level = ceil(NL * bands) / bands;
        float spec = NL > 0.0 && pow(max(dot(normalize(L + V), N), 0.0), shininess) > 0.5 ? 1.0
                                                                                         : 0.0;
        color = ambient + atten * (level * Ld + spec * Ls);
        // docs:end toon
    } else {
        // docs:begin half-lambert
        // Half-Lambert (wrap) lighting: L.N remapped from [-1, 1] to [0, 1] and squared, so
        // light wraps past the terminator and the unlit side keeps its shape.
        float wrap = dot(N, L) * 0.5 + 0.5;
        color = ambient + atten * (wrap * wrap * Ld +
                                   specular_term(N, L, V, scene.light_specular.rgb,
                                                 scene.material_specular.rgb, shininess));
        // docs:end half-lambert
    }
    out_color = vec4(color, 1.0);
}
