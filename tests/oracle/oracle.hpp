// The CPU reference for the lighting samples: the lecture's equation, written from its slides in
// C++ with GLM, evaluated at the surface point each pixel's centre ray hits.
//
//   color = ambient_light x ambient_material
//         + 1 / (kc + kl d + kq d^2) x [ max(L.N, 0) x diffuse_light x diffuse_material
//                                      + max(H.N, 0)^shininess x specular_light x specular_material
//                                      ]
//   with the specular term 0 where L.N <= 0.
//
// It shares nothing with the shaders but the scene description: the mesh, the camera, and the
// light and material values, which tests copy into the oracle's own structs below from each
// sample's scene.hpp. Rays and mesh intersection come from the harness (raycast.hpp): a hit's
// world-space barycentrics are the rasterizer's perspective-correct interpolation weights.
#pragma once

#include "imagecheck.hpp"
#include "raycast.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace lit::oracle {

struct Light {
    glm::vec3 position{0.0f};
    glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};
    float kc = 1.0f, kl = 0.0f, kq = 0.0f;
    // Infinitely far away in the direction `position`: L is constant and there is no
    // attenuation (the factor is 1).
    bool directional = false;
};

struct Material {
    glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};
    float shininess = 1.0f;
};

struct Terms {
    bool ambient = true, diffuse = true, specular = true;
};

// A point on a surface in world space; `normal` is a unit vector. For frames (expect()), also
// what a textured shader needs: the interpolated texture coordinates and tangent, the screen
// derivatives of the coordinates (for mip level selection, as the GPU takes them between
// neighbouring pixels), and which object was hit.
struct Surface {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    glm::vec2 uv{0.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f}; // world space xyz (not renormalised), w: sign
    glm::vec2 duv_dx{0.0f}, duv_dy{0.0f};      // d(uv) per pixel to the right and downwards
    int object = -1;
};

// L: the unit vector from the surface point towards the light.
glm::vec3 to_light(const Light& light, const Surface& s);
// d: the distance from the surface point to the light.
float light_distance(const Light& light, const Surface& s);

// The lecture's terms, one function per slide.
glm::vec3 ambient_term(const Light& light, const Material& m);
glm::vec3 diffuse_term(const Light& light, const Material& m, const Surface& s);
float attenuation(const Light& light, float d);
glm::vec3 specular_term(const Light& light, const Material& m, const Surface& s, glm::vec3 eye);
// The whole equation, each term included only when switched on in `terms`.
glm::vec3 lighting(const Light& light, const Material& m, const Terms& terms, const Surface& s,
                   glm::vec3 eye);

// The point of a sphere where N = H, the unit half vector between L and V: the peak of the
// Blinn-Phong highlight. Solves N(P) = H(P) for P on the sphere by fixed-point iteration.
glm::vec3 highlight_point(glm::vec3 centre, float radius, glm::vec3 light, glm::vec3 eye);

// ---------------------------------------------------------------------------------------------
// Whole frames

// The colour a surface point shows (unclamped).
using Shader = std::function<glm::vec3(const Surface&)>;
// The lecture's equation seen from `eye`, as a Shader.
Shader equation(const Light& light, const Material& m, const Terms& terms, glm::vec3 eye);

// Where a sample's shader evaluates the equation, and so what the rasterizer interpolates.
enum class Shading {
    PerPixel,  // at every pixel, from the interpolated position and (renormalised) normal
    PerVertex, // at the three vertices; the colours are interpolated (Gouraud)
    Flat,      // at the triangle's first (provoking) vertex, for the whole triangle
};

struct Object {
    const MeshData* mesh = nullptr;
    glm::mat4 model{1.0f}; // object -> world; rigid, so it turns normals as it turns positions
    Shading shading = Shading::PerPixel;
};

// What the oracle finds at one pixel.
struct Pixel {
    int object = -1; // index into the object list; -1: the centre ray hits nothing
    int triangle = -1;
    // Not on a silhouette edge: the rays through the four corners hit the same object as the
    // centre ray (for Flat objects, the same triangle; for background pixels, nothing).
    bool interior = false;
    Surface surface;       // at the centre hit, interpolated as a per-pixel shader sees it
    glm::vec3 color{0.0f}; // what the equation gives there, unclamped
};

struct Expected {
    int width = 0, height = 0; // of the whole frame
    test::Viewport viewport;   // the part of it the oracle cast (the rest stays background)
    std::vector<Pixel> pixels; // row-major, width x height

    const Pixel& at(int x, int y) const { return pixels[size_t(y) * width + x]; }
    // The expected frame as an 8-bit UNORM target stores it (clamped, rounded).
    img::Image image(glm::vec3 background) const;
    // Selects the interior object pixels.
    img::Mask interior_object() const;
};

// Casts every pixel of `viewport`, in a frame of `width` x `height`, through `camera` into
// `objects` (the nearest front-facing hit wins, as with a depth test and back-face culling),
// and evaluates `shader` as each object's shading mode says.
Expected expect(const OrbitCamera& camera, const test::Viewport& viewport, int width, int height,
                const std::vector<Object>& objects, const Shader& shader);

// How a frame agrees with the oracle on the interior object pixels of its viewport.
struct Agreement {
    img::DiffReport diff;
    int tolerance = 0;
    double fraction_within() const; // of the compared pixels, within tolerance
    // "99.98% of 4210 interior object pixels within 2/255; max error ..., worst at ..."
    std::string describe() const;
};
Agreement compare(const img::Image& frame, const Expected& expected, int tolerance);

// The acceptance rule as a gtest expectation: at least `min_fraction` of at least
// `min_pixels` interior object pixels within `tolerance`, and none off by more than
// `max_error` (the few pixels a fraction lets through may be rounding, not a wrong term: a
// dropped clamp that lights a handful of pixels wrongly by half the range fails here). Prints
// the report either way; on failure writes the expected frame next to the rendered one
// (`artifacts`/`tag`-expected.png).
void expect_agreement(const img::Image& frame, const Expected& expected, const std::string& tag,
                      const std::filesystem::path& artifacts = {}, int tolerance = 2,
                      double min_fraction = 0.995, size_t min_pixels = 500, int max_error = 32);

// The pixel a world-space point projects to (y down), for probes.
glm::vec2 project(const OrbitCamera& camera, const test::Viewport& viewport, glm::vec3 p);

} // namespace lit::oracle
