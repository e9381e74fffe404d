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
    if (light.directional)
        return glm::normalize(light.position);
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
    if (light.directional)
        return 1.0f;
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
    std::vector<glm::vec3> tangent;          // per vertex, world space
    std::vector<glm::vec3> vertex_color;     // the shader at each vertex (PerVertex, Flat)
};

struct RayHit {
    float distance;
    int object, triangle;
    glm::vec3 barycentric;
};

WorldObject prepare(const Object& o, const Shader& shader) {
    WorldObject w{&o, {}, {}, {}, {}};
    const glm::mat3 turn(o.model);
    for (const Vertex& v : o.mesh->vertices) {
        w.position.push_back(glm::vec3(o.model * glm::vec4(v.position, 1)));
        w.normal.push_back(glm::normalize(turn * v.normal));
        w.tangent.push_back(turn * glm::vec3(v.tangent));
    }
    if (o.shading != Shading::PerPixel)
        for (size_t i = 0; i < w.position.size(); ++i) {
            const Vertex& v = o.mesh->vertices[i];
            w.vertex_color.push_back(shader({w.position[i],
                                             w.normal[i],
                                             v.uv,
                                             glm::vec4(w.tangent[i], v.tangent.w),
                                             {},
                                             {},
                                             -1}));
        }
    return w;
}

// Every ray starts at the eye, so a triangle can only be hit by rays through the pixels its
// projection covers. Triangles are binned by that pixel box (grown by a pixel) into square
// tiles of the viewport, and a ray tests only its tile's. The test itself is exact.
class Tiles {
public:
    static constexpr int kTile = 8;

    Tiles(const OrbitCamera& camera, const test::Viewport& vp,
          const std::vector<WorldObject>& world)
        : vp_(vp), nx_(int(vp.width) / kTile + 1), ny_(int(vp.height) / kTile + 1),
          cells_(size_t(nx_) * ny_) {
        const glm::mat4 clip = camera.projection(vp.width / vp.height) * camera.view();
        for (size_t o = 0; o < world.size(); ++o) {
            const auto& idx = world[o].object->mesh->indices;
            for (size_t t = 0; t + 2 < idx.size(); t += 3) {
                glm::vec2 lo(INFINITY), hi(-INFINITY);
                bool behind = false; // crosses the eye's plane: its projection is unbounded
                for (int k = 0; k < 3; ++k) {
                    const glm::vec4 c = clip * glm::vec4(world[o].position[idx[t + k]], 1);
                    behind |= c.w < 1e-4f;
                    const glm::vec2 px{(c.x / c.w + 1) / 2 * vp.width,
                                       (1 - c.y / c.w) / 2 * vp.height};
                    lo = glm::min(lo, px);
                    hi = glm::max(hi, px);
                }
                const int x0 = behind ? 0 : cell(lo.x - 1, nx_),
                          x1 = behind ? nx_ - 1 : cell(hi.x + 1, nx_);
                const int y0 = behind ? 0 : cell(lo.y - 1, ny_),
                          y1 = behind ? ny_ - 1 : cell(hi.y + 1, ny_);
                if (!behind &&
                    (hi.x < -1 || hi.y < -1 || lo.x > vp.width + 1 || lo.y > vp.height + 1))
                    continue;
                for (int y = y0; y <= y1; ++y)
                    for (int x = x0; x <= x1; ++x)
                        cells_[size_t(y) * nx_ + x].push_back({int(o), int(t / 3)});
            }
        }
    }

    // The candidates for the ray through frame pixel coordinates (px, py).
    const std::vector<std::pair<int, int>>& at(float px, float py) const {
        return cells_[size_t(cell(py - vp_.y, ny_)) * nx_ + cell(px - vp_.x, nx_)];
    }

private:
    static int cell(float p, int n) { return std::clamp(int(std::floor(p / kTile)), 0, n - 1); }

    test::Viewport vp_;
    int nx_, ny_;
    std::vector<std::vector<std::pair<int, int>>> cells_; // (object, triangle)
};

// The nearest front-facing candidate along the ray.
std::optional<RayHit> cast(const std::vector<WorldObject>& world, const Tiles& tiles,
                           const test::Ray& ray, float px, float py) {
    std::optional<RayHit> best;
    for (auto [o, t] : tiles.at(px, py)) {
        const auto& idx = world[o].object->mesh->indices;
        const auto& pos = world[o].position;
        const glm::vec3 p0 = pos[idx[3 * t]], p1 = pos[idx[3 * t + 1]], p2 = pos[idx[3 * t + 2]];
        const auto hit = test::intersect_triangle(ray, p0, p1, p2);
        if (!hit || (best && hit->distance >= best->distance))
            continue;
        best = RayHit{hit->distance, o, t, hit->barycentric};
    }
    return best;
}

// The barycentric weights of where `ray` meets the plane of triangle (p0, p1, p2), inside it or
// not: a neighbouring pixel's view of the same triangle, for screen-space derivatives.
glm::vec3 plane_weights(const test::Ray& ray, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2) {
    const glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
    const float t = glm::dot(p0 - ray.origin, n) / glm::dot(ray.direction, n);
    const glm::vec3 p = ray.origin + t * ray.direction;
    const float area = glm::dot(n, n);
    const float b1 = glm::dot(glm::cross(p - p0, p2 - p0), n) / area;
    const float b2 = glm::dot(glm::cross(p1 - p0, p - p0), n) / area;
    return {1 - b1 - b2, b1, b2};
}

} // namespace

Expected expect(const OrbitCamera& camera, const test::Viewport& vp, int width, int height,
                const std::vector<Object>& objects, const Shader& shader) {
    std::vector<WorldObject> world;
    for (const Object& o : objects)
        world.push_back(prepare(o, shader));
    const Tiles tiles(camera, vp, world);

    Expected out{width, height, vp, std::vector<Pixel>(size_t(width) * height)};
    const int x0 = int(vp.x), y0 = int(vp.y), w = int(vp.width), h = int(vp.height);
    // Pixel corners are shared by up to four pixels: cast each once.
    std::vector<std::pair<int, int>> corner(size_t(w + 1) * (h + 1)); // (object, triangle)
    for (int j = 0; j <= h; ++j)
        for (int i = 0; i <= w; ++i) {
            const float px = float(x0 + i), py = float(y0 + j);
            auto hit = cast(world, tiles, test::camera_ray(camera, vp, px, py), px, py);
            corner[size_t(j) * (w + 1) + i] =
                hit ? std::pair{hit->object, hit->triangle} : std::pair{-1, -1};
        }

    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            Pixel& px = out.pixels[size_t(y0 + j) * width + (x0 + i)];
            const float cx = x0 + i + 0.5f, cy = y0 + j + 0.5f;
            const auto hit = cast(world, tiles, test::camera_ray(camera, vp, cx, cy), cx, cy);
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
            const auto& verts = objects[hit->object].mesh->vertices;
            auto uv_at = [&](glm::vec3 w) {
                return w.x * verts[v[0]].uv + w.y * verts[v[1]].uv + w.z * verts[v[2]].uv;
            };
            px.surface.uv = uv_at(b);
            px.surface.tangent =
                glm::vec4(b.x * wo.tangent[v[0]] + b.y * wo.tangent[v[1]] + b.z * wo.tangent[v[2]],
                          verts[v[0]].tangent.w);
            const glm::vec3 q0 = wo.position[v[0]], q1 = wo.position[v[1]], q2 = wo.position[v[2]];
            px.surface.duv_dx =
                uv_at(plane_weights(test::camera_ray(camera, vp, cx + 1, cy), q0, q1, q2)) -
                px.surface.uv;
            px.surface.duv_dy =
                uv_at(plane_weights(test::camera_ray(camera, vp, cx, cy + 1), q0, q1, q2)) -
                px.surface.uv;
            px.surface.object = hit->object;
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
                      size_t min_pixels, int max_error) {
    const Agreement a = compare(frame, expected, tolerance);
    std::printf("[oracle] %s: %s\n", tag.c_str(), a.describe().c_str());
    EXPECT_GE(a.diff.compared, min_pixels) << tag << ": too few pixels on the object";
    EXPECT_GE(a.fraction_within(), min_fraction) << tag << " vs the oracle: " << a.describe();
    EXPECT_LE(a.diff.max_error, max_error) << tag << " vs the oracle: " << a.describe();
    if (!artifacts.empty() && (a.diff.compared < min_pixels || a.fraction_within() < min_fraction ||
                               a.diff.max_error > max_error))
        img::save(expected.image(glm::vec3(0)), artifacts / (tag + "-expected.png"));
}

glm::vec2 project(const OrbitCamera& camera, const test::Viewport& vp, glm::vec3 p) {
    const glm::vec4 clip =
        camera.projection(vp.width / vp.height) * camera.view() * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {vp.x + (ndc.x + 1) / 2 * vp.width, vp.y + (1 - ndc.y) / 2 * vp.height};
}

} // namespace lit::oracle
