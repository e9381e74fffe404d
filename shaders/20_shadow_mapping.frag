#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "shadow.h"
#include "lighting.glsl"

layout(set = LIT_SET_SCENE, binding = LIT_BINDING_SCENE) uniform SceneBlock { Scene scene; };
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_SHADOW_MAP) uniform sampler2DShadow shadow_map;
layout(set = LIT_SET_SAMPLE, binding = LIT_BINDING_SHADOW) uniform ShadowBlock { Shadow shadow; };
layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;

// docs:begin visibility
// How much of the light reaches P: 1 lit, 0 in shadow. P is taken into the light's clip space,
// as the depth pass took the scene; its depth there is compared with the depth the shadow map
// stored at that spot (the comparison sampler returns 1 where P's depth <= the stored one).
// PCF averages the comparisons over a (2r + 1)^2 square of texels around it, softening the
// staircase of the map's texels into a gradient.
float visibility(vec3 P) {
    vec4 clip = shadow.light_view_proj * vec4(P, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    if (clip.w <= 0.0 || any(greaterThan(abs(ndc.xy), vec2(1.0))) || ndc.z > 1.0)
        return 1.0; // outside the light's frustum: nothing there casts a shadow
    float used = shadow.params.y, whole = shadow.params.z;
    // The depth pass drew into the top-left used x used texels of the image.
    vec2 texel = ndc.xy * 0.5 + 0.5;
    texel *= used;
    int r = int(shadow.params.x);
    float sum = 0.0;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            vec2 t = clamp(texel + vec2(dx, dy), vec2(0.5), vec2(used - 0.5));
            sum += texture(shadow_map, vec3(t / whole, ndc.z));
        }
    return sum / float((2 * r + 1) * (2 * r + 1));
}
// docs:end visibility

void main() {
    vec3 P = v_position;
    vec3 N = normalize(v_normal);
    vec3 L = normalize(scene.light_position.xyz - P);
    vec3 V = normalize(scene.eye.xyz - P);
    float d = distance(scene.light_position.xyz, P);
    vec3 ambient = ambient_term(scene.light_ambient.rgb, scene.material_ambient.rgb);
    vec3 diffuse = diffuse_term(N, L, scene.light_diffuse.rgb, scene.material_diffuse.rgb);
    vec3 specular = specular_term(N, L, V, scene.light_specular.rgb, scene.material_specular.rgb,
                                  scene.material_specular.w);
    // docs:begin shadowed
    // A shadow takes away what the light brings, diffuse and specular, and leaves the ambient
    // term, which has no direction and so no shadow.
    vec3 color = scene.terms.x * ambient + visibility(P) * attenuation(d, scene.attenuation.xyz) *
                                               (scene.terms.y * diffuse + scene.terms.z * specular);
    // docs:end shadowed
    out_color = vec4(color, 1.0);
}
