// Tangent-space normal mapping: the normal a normal-map texel describes, turned into world space
// by the surface's tangent frame (TBN), and the lecture's equation with per-texel materials.
//
// Include after shared.h and lighting.glsl.
#ifndef LIT_NORMAL_MAPPING_GLSL
#define LIT_NORMAL_MAPPING_GLSL

// docs:begin decode
// The map stores map = n / 2 + 0.5, so n = 2 map - 1. Maps made for "green down" (DirectX's
// convention) have y pointing down the image, against this suite's (glTF's) "green up".
vec3 decode_normal(vec3 texel, bool green_down) {
    vec3 n = texel * 2.0 - 1.0;
    if (green_down)
        n.y = -n.y;
    return n;
}
// docs:end decode

// docs:begin tbn
// N and tangent as interpolated across the triangle, in world space. Interpolation leaves T
// neither unit nor perpendicular to N: Gram-Schmidt takes out its N component. The bitangent
// B = cross(N, T) * tangent.w points up the image (glTF's handedness sign in w, which is -1
// where the texture is mirrored), so the columns T, B, N turn tangent space into world space.
vec3 mapped_normal(vec3 N, vec4 tangent, vec3 texel, bool green_down) {
    vec3 T = normalize(tangent.xyz - dot(tangent.xyz, N) * N);
    vec3 B = cross(N, T) * tangent.w;
    return normalize(mat3(T, B, N) * decode_normal(texel, green_down));
}
// docs:end tbn

// docs:begin with-maps
// The lecture's equation at P with unit normal N, where the maps scale each material term per
// texel: ambient_material x ambient_scale, diffuse_material x diffuse_scale (the colour map),
// specular_material x specular_scale.
vec3 lighting_with_maps(Scene scene, vec3 P, vec3 N, vec3 ambient_scale, vec3 diffuse_scale,
                        vec3 specular_scale) {
    vec3 L = normalize(scene.light_position.xyz - P);
    vec3 V = normalize(scene.eye.xyz - P);
    float d = distance(scene.light_position.xyz, P);
    vec3 ambient =
        ambient_term(scene.light_ambient.rgb, scene.material_ambient.rgb * ambient_scale);
    vec3 diffuse =
        diffuse_term(N, L, scene.light_diffuse.rgb, scene.material_diffuse.rgb * diffuse_scale);
    vec3 specular = specular_term(N, L, V, scene.light_specular.rgb,
                                  scene.material_specular.rgb * specular_scale,
                                  scene.material_specular.w);
    return scene.terms.x * ambient + attenuation(d, scene.attenuation.xyz) *
                                         (scene.terms.y * diffuse + scene.terms.z * specular);
}
// docs:end with-maps

#endif
