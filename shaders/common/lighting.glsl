// The lecture's lighting equation, one function per term, as its slides write them. Every
// vector is in world space; N, L and V are unit vectors: the surface normal, the direction from
// the surface point to the light, and the direction from it to the eye.
//
// Include after shared.h: lighting() takes the frame's Scene block.
#ifndef LIT_LIGHTING_GLSL
#define LIT_LIGHTING_GLSL

// docs:begin ambient_term
// ambient = ambient_light x ambient_material: no direction, so no N and no L.
vec3 ambient_term(vec3 light_ambient, vec3 material_ambient) {
    return light_ambient * material_ambient;
}
// docs:end ambient_term

// docs:begin diffuse_term
// diffuse = max(L.N, 0) x diffuse_light x diffuse_material: Lambert's cosine, and no light at
// all past the terminator, where the surface faces away from the light.
vec3 diffuse_term(vec3 N, vec3 L, vec3 light_diffuse, vec3 material_diffuse) {
    return max(dot(L, N), 0.0) * light_diffuse * material_diffuse;
}
// docs:end diffuse_term

// docs:begin attenuation
// attenuation factor = 1 / (kc + kl d + kq d^2), d = distance from the surface to the light;
// k = (kc, kl, kq).
float attenuation(float d, vec3 k) {
    return 1.0 / (k.x + k.y * d + k.z * d * d);
}
// docs:end attenuation

// docs:begin specular_term
// specular = max(H.N, 0)^shininess x specular_light x specular_material, with H the unit vector
// half way between L and V (Blinn-Phong); 0 where the surface faces away from the light.
vec3 specular_term(vec3 N, vec3 L, vec3 V, vec3 light_specular, vec3 material_specular,
                   float shininess) {
    if (dot(L, N) <= 0.0)
        return vec3(0.0);
    vec3 H = normalize(L + V);
    return pow(max(dot(H, N), 0.0), shininess) * light_specular * material_specular;
}
// docs:end specular_term

// docs:begin lighting
// The whole equation at surface point P with unit normal N, each term switched by scene.terms:
//   color = ambient + attenuation x (diffuse + specular)
// A light with w = 0 is at infinity in the direction xyz (a directional light, like the sun):
// L is the same at every point and the light is not attenuated. xyz - P w is the way to the
// light for both kinds, so one vector and one square root serve both (a choice between two
// ways would compute both, at every pixel).
vec3 lighting(Scene scene, vec3 P, vec3 N) {
    vec3 to_light = scene.light_position.xyz - P * scene.light_position.w;
    float d = length(to_light);
    vec3 L = to_light / d;
    vec3 V = normalize(scene.eye.xyz - P);
    vec3 ambient = ambient_term(scene.light_ambient.rgb, scene.material_ambient.rgb);
    vec3 diffuse = diffuse_term(N, L, scene.light_diffuse.rgb, scene.material_diffuse.rgb);
    vec3 specular = specular_term(N, L, V, scene.light_specular.rgb, scene.material_specular.rgb,
                                  scene.material_specular.w);
    float factor = scene.light_position.w == 0.0 ? 1.0 : attenuation(d, scene.attenuation.xyz);
    return scene.terms.x * ambient + factor * (scene.terms.y * diffuse + scene.terms.z * specular);
}
// docs:end lighting

#endif
