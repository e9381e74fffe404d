// What the tests of the samples that light with texture maps (16 onwards) share: the oracle's
// normal mapping, written from the tangent-space rules (glTF's handedness, green up), the
// normal map's CPU reference (15's formula), and the lecture's equation with per-texel
// materials sampled by the CPU texture sampler.
#pragma once

#include "cpu_texture.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <functional>
#include <optional>

namespace lit::test {

inline ImageData read_asset(const std::string& name) {
    return read_image(std::filesystem::path(LIT_SOURCE_ASSET_DIR) / name);
}

// A height map of one value everywhere: its normals all point straight out of the surface.
inline std::filesystem::path flat_height_map(const std::string& id) {
    const std::filesystem::path path = artifact_dir(id) / "height-flat.png";
    img::save(img::Image::filled(16, 16, {90, 90, 90, 255}), path);
    return path;
}

// 15's normal map from the formula: central differences with clamped coordinates,
// n = normalize(-s du, s dv, 1), stored as n / 2 + 0.5 (y flips: rows run down the image).
inline img::Image normal_map_reference(const ImageData& heights, float strength) {
    const int w = int(heights.width), h = int(heights.height);
    img::Image out = img::Image::filled(w, h, {});
    auto height = [&](int x, int y) {
        x = std::clamp(x, 0, w - 1);
        y = std::clamp(y, 0, h - 1);
        return heights.rgba[(size_t(y) * w + x) * 4] / 255.0f;
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float du = (height(x + 1, y) - height(x - 1, y)) / 2;
            const float dv = (height(x, y + 1) - height(x, y - 1)) / 2;
            const glm::vec3 e =
                glm::normalize(glm::vec3(-strength * du, strength * dv, 1)) * 0.5f + 0.5f;
            out.at(x, y) = {uint8_t(std::lround(e.x * 255)), uint8_t(std::lround(e.y * 255)),
                            uint8_t(std::lround(e.z * 255)), 255};
        }
    return out;
}

// The world-space normal a normal-map texel describes at surface point s: the tangent made
// perpendicular to the normal, the bitangent cross(N, T) * w pointing up the image, and the
// decoded n = 2 texel - 1 (its y negated for a green-down map) taken along T, B and N.
inline glm::vec3 mapped_normal(const oracle::Surface& s, glm::vec3 texel, bool green_down) {
    const glm::vec3 N = s.normal, t = glm::vec3(s.tangent);
    const glm::vec3 T = glm::normalize(t - glm::dot(t, N) * N);
    const glm::vec3 B = glm::cross(N, T) * s.tangent.w;
    glm::vec3 n = texel * 2.0f - 1.0f;
    if (green_down)
        n.y = -n.y;
    return glm::normalize(n.x * T + n.y * B + n.z * N);
}

// The maps a frame is lit with, each sampled as the sample sets it up (maps::kNormalSampler
// for the normal map, mip-mapped linear for the others); absent ones scale by 1.
struct Maps {
    std::optional<oracle::CpuTexture> color, normal, specular, ambient;
    bool green_down = false;
};

inline oracle::CpuTexture color_map() {
    return {read_asset(maps::kColorMap), true, true};
}
inline oracle::CpuTexture data_map(const std::string& name) {
    return {read_asset(name), true, false};
}
inline oracle::CpuTexture normal_map(const ImageData& texels) {
    return {texels, false, false, maps::kNormalSampler};
}

// The lecture's equation with the normal from the normal map and each material term scaled by
// its map's texel (red channel for the one-channel maps).
inline oracle::Shader equation_with_maps(const oracle::Light& light, const oracle::Material& m,
                                         const oracle::Terms& terms, glm::vec3 eye,
                                         std::shared_ptr<const Maps> maps) {
    return [=](const oracle::Surface& s) {
        auto sample = [&](const std::optional<oracle::CpuTexture>& t) {
            return t ? glm::vec3(t->sample(s.uv, s.duv_dx, s.duv_dy)) : glm::vec3(1.0f);
        };
        oracle::Surface lit_surface = s;
        if (maps->normal)
            lit_surface.normal = mapped_normal(s, sample(maps->normal), maps->green_down);
        oracle::Material texel_material = m;
        texel_material.ambient *= glm::vec3(sample(maps->ambient).r);
        texel_material.diffuse *= sample(maps->color);
        texel_material.specular *= glm::vec3(sample(maps->specular).r);
        return oracle::lighting(light, texel_material, terms, lit_surface, eye);
    };
}

} // namespace lit::test
