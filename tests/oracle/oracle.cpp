#include "oracle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <optional>

namespace lit::oracle {

// ---------------------------------------------------------------------------------------------
// The equation

glm::vec3 to_light(const Light& light, const Surface& s) {
    return glm::normalize(light.position - s.position);
}

float light_distance(const Light& light, const Surface& s) {
    return glm::length(light.position - s.position);
}

glm::vec3 ambient_term(const Light& light, const Material& m) {
    return light.ambient * m.ambient;
}

glm::vec3 diffuse_term(const Light& light, const Material& m, const Surface& s) {
    const float l_dot_n = glm::dot(to_light(light, s), s.normal);
    return std::max(l_dot_n, 0.0f) * light.diffuse * m.diffuse;
}

float attenuation(const Light& light, float d) {
    return 1.0f / (light.kc + light.kl * d + light.kq * d * d);
}

glm::vec3 specular_term(const Light& light, const Material& m, const Surface& s, glm::vec3 eye) {
    const glm::vec3 L = to_light(light, s);
    // The slide: no highlight on a surface the light does not reach.
    if (glm::dot(L, s.normal) <= 0.0f)
        return glm::vec3(0.0f);
    const glm::vec3 V = glm::normalize(eye - s.position);
    const glm::vec3 H = glm::normalize(L + V); // half way between "to the light" and "to the eye"
    const float h_dot_n = std::max(glm::dot(H, s.normal), 0.0f);
    return std::pow(h_dot_n, m.shininess) * light.specular * m.specular;
}

glm::vec3 lighting(const Light& light, const Material& m, const Terms& terms, const Surface& s,
                   glm::vec3 eye) {
    glm::vec3 color(0.0f), lit(0.0f);
    if (terms.ambient)
        color += ambient_term(light, m);
    if (terms.diffuse)
        lit += diffuse_term(light, m, s);
    if (terms.specular)
        lit += specular_term(light, m, s, eye);
    return color + attenuation(light, light_distance(light, s)) * lit;
}

glm::vec3 highlight_point(glm::vec3 centre, float radius, glm::vec3 light, glm::vec3 eye) {
    // On a sphere N(P) = (P - centre) / radius, so N = H(P) is a fixed point of
    // N -> H(centre + radius N). Far from the sphere H changes slowly with P, so it converges.
    auto half = [&](glm::vec3 p) {
        return glm::normalize(glm::normalize(light - p) + glm::normalize(eye - p));
    };
    glm::vec3 n = half(centre);
    for (int i = 0; i < 200; ++i) {
        const glm::vec3 next = half(centre + radius * n);
        const bool done = glm::length(next - n) < 1e-7f;
        n = next;
        if (done)
            break;
    }
    return centre + radius * n;
}

Shader equation(const Light& light, const Material& m, const Terms& terms, glm::vec3 eye) {
    return [=](const Surface& s) { return lighting(light, m, terms, s, eye); };
}

// ---------------------------------------------------------------------------------------------
// Casting a frame

namespace {

// An object in world space, ready for many rays.
struct WorldObject {
    const Object* object;
    std::vector<glm::vec3> position, normal; // per vertex, world space
    std::vector<glm::vec3> vertex_color;     // the shader at each vertex (PerVertex, Flat)
    glm::vec3 centre{0.0f};                  // bounding sphere, to skip rays that miss
    float radius = 0;
};

struct RayHit {
    float distance;
    int object, triangle;
    glm::vec3 barycentric;
};

WorldObject prepare(const Object& o, const Shader& shader) {
    WorldObject w{&o, {}, {}, {}, {}, 0};
    const glm::mat3 turn(o.model);
    for (const Vertex& v : o.mesh->vertices) {
        w.position.push_back(glm::vec3(o.model * glm::vec4(v.position, 1)));
        w.normal.push_back(glm::normalize(turn * v.normal));
    }
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (glm::vec3 p : w.position) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    w.centre = (lo + hi) / 2.0f;
    for (glm::vec3 p : w.position)
        w.radius = std::max(w.radius, glm::length(p - w.centre));
    w.radius *= 1.001f;
    if (o.shading != Shading::PerPixel)
        for (size_t i = 0; i < w.position.size(); ++i)
            w.vertex_color.push_back(shader({w.position[i], w.normal[i]}));
    return w;
}

// The nearest front-facing triangle along the ray (Moller-Trumbore; back faces are culled on
// the GPU, so they are skipped here).
void intersect(const WorldObject& w, int index, const test::Ray& ray, std::optional<RayHit>& best) {
    const glm::vec3 oc = ray.origin - w.centre;
    const float along = glm::dot(oc, ray.direction);
    if (glm::dot(oc, oc) - along * along > w.radius * w.radius)
        return;
    const auto& idx = w.object->mesh->indices;
    for (size_t t = 0; t + 2 < idx.size(); t += 3) {
        const glm::vec3 p0 = w.position[idx[t]], p1 = w.position[idx[t + 1]],
                        p2 = w.position[idx[t + 2]];
        const glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
        const glm::vec3 p = glm::cross(ray.direction, e2);
        const float det = glm::dot(e1, p);
        if (det <= 1e-12f)
            continue;
        const glm::vec3 s = ray.origin - p0;
        const float u = glm::dot(s, p) / det;
        if (u < 0 || u > 1)
            continue;
        const glm::vec3 q = glm::cross(s, e1);
        const float v = glm::dot(ray.direction, q) / det;
        if (v < 0 || u + v > 1)
            continue;
        const float d = glm::dot(e2, q) / det;
        if (d <= 0 || (best && d >= best->distance))
            continue;
        best = RayHit{d, index, int(t / 3), {1 - u - v, u, v}};
    }
}

std::optional<RayHit> cast(const std::vector<WorldObject>& world, const test::Ray& ray) {
    std::optional<RayHit> best;
    for (size_t i = 0; i < world.size(); ++i)
        intersect(world[i], int(i), ray, best);
    return best;
}

} // namespace

Expected expect(const OrbitCamera& camera, const test::Viewport& vp, int width, int height,
                const std::vector<Object>& objects, const Shader& shader) {
    std::vector<WorldObject> world;
    for (const Object& o : objects)
        world.push_back(prepare(o, shader));

    Expected out{width, height, vp, std::vector<Pixel>(size_t(width) * height)};
    const int x0 = int(vp.x), y0 = int(vp.y), w = int(vp.width), h = int(vp.height);
    // Pixel corners are shared by up to four pixels: cast each once.
    std::vector<std::pair<int, int>> corner(size_t(w + 1) * (h + 1)); // (object, triangle)
    for (int j = 0; j <= h; ++j)
        for (int i = 0; i <= w; ++i) {
            auto hit = cast(world, test::camera_ray(camera, vp, float(x0 + i), float(y0 + j)));
            corner[size_t(j) * (w + 1) + i] =
                hit ? std::pair{hit->object, hit->triangle} : std::pair{-1, -1};
        }

    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            Pixel& px = out.pixels[size_t(y0 + j) * width + (x0 + i)];
            const auto hit =
                cast(world, test::camera_ray(camera, vp, x0 + i + 0.5f, y0 + j + 0.5f));
            px.object = hit ? hit->object : -1;
            px.triangle = hit ? hit->triangle : -1;
            const bool flat = hit && objects[hit->object].shading == Shading::Flat;
            px.interior = true;
            for (int c = 0; c < 4; ++c) {
                const auto [o, t] = corner[size_t(j + c / 2) * (w + 1) + (i + c % 2)];
                if (o != px.object || (flat && t != px.triangle))
                    px.interior = false;
            }
            if (!hit)
                continue;

            const WorldObject& wo = world[hit->object];
            const auto& idx = objects[hit->object].mesh->indices;
            const uint32_t v[3] = {idx[3 * hit->triangle], idx[3 * hit->triangle + 1],
                                   idx[3 * hit->triangle + 2]};
            const glm::vec3 b = hit->barycentric;
            px.surface.position =
                b.x * wo.position[v[0]] + b.y * wo.position[v[1]] + b.z * wo.position[v[2]];
            px.surface.normal = glm::normalize(b.x * wo.normal[v[0]] + b.y * wo.normal[v[1]] +
                                               b.z * wo.normal[v[2]]);
            switch (objects[hit->object].shading) {
            case Shading::PerPixel:
                px.color = shader(px.surface);
                break;
            case Shading::PerVertex:
                px.color = b.x * wo.vertex_color[v[0]] + b.y * wo.vertex_color[v[1]] +
                           b.z * wo.vertex_color[v[2]];
                break;
            case Shading::Flat:
                px.color = wo.vertex_color[v[0]];
                break;
            }
        }
    return out;
}

img::Image Expected::image(glm::vec3 background) const {
    img::Image image = img::Image::filled(width, height, test::to_rgba8(background));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            if (at(x, y).object >= 0)
                image.at(x, y) = test::to_rgba8(at(x, y).color);
    return image;
}

img::Mask Expected::interior_object() const {
    return [this](int x, int y) { return at(x, y).object >= 0 && at(x, y).interior; };
}

double Agreement::fraction_within() const {
    return diff.compared ? 1.0 - double(diff.over_tolerance) / double(diff.compared) : 0.0;
}

std::string Agreement::describe() const {
    char head[160];
    std::snprintf(head, sizeof head, "%.2f%% of %zu interior object pixels within %d/255; ",
                  100.0 * fraction_within(), diff.compared, tolerance);
    return head + diff.describe();
}

Agreement compare(const img::Image& frame, const Expected& expected, int tolerance) {
    // Background pixels are never compared, so its colour does not matter here.
    return {img::diff(frame, expected.image(glm::vec3(0)), tolerance, expected.interior_object()),
            tolerance};
}

void expect_agreement(const img::Image& frame, const Expected& expected, const std::string& tag,
                      const std::filesystem::path& artifacts, int tolerance, double min_fraction,
                      size_t min_pixels) {
    const Agreement a = compare(frame, expected, tolerance);
    std::printf("[oracle] %s: %s\n", tag.c_str(), a.describe().c_str());
    EXPECT_GE(a.diff.compared, min_pixels) << tag << ": too few pixels on the object";
    EXPECT_GE(a.fraction_within(), min_fraction) << tag << " vs the oracle: " << a.describe();
    if (!artifacts.empty() && (a.diff.compared < min_pixels || a.fraction_within() < min_fraction))
        img::save_png(expected.image(glm::vec3(0)), artifacts / (tag + "-expected.png"));
}

glm::vec2 project(const OrbitCamera& camera, const test::Viewport& vp, glm::vec3 p) {
    const glm::vec4 clip =
        camera.projection(vp.width / vp.height) * camera.view() * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {vp.x + (ndc.x + 1) / 2 * vp.width, vp.y + (1 - ndc.y) / 2 * vp.height};
}

} // namespace lit::oracle
