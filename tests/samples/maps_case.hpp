// What the tests of the samples that light with texture maps (16 onwards) share: the oracle's
// normal mapping, written from the tangent-space rules (glTF's handedness, green up), the
// normal map's CPU reference (15's formula), and the lecture's equation with per-texel
// materials sampled by the CPU texture sampler.
#pragma once

#include "cpu_texture.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <cmath>
#include <cstring>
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

// 15's formula for the normal at texel (x, y): central differences with clamped coordinates,
// n = normalize(-s du, s dv, 1) (y flips: rows run down the image).
inline glm::vec3 reference_normal(const ImageData& heights, float strength, int x, int y) {
    const int w = int(heights.width), h = int(heights.height);
    auto height = [&](int i, int j) {
        i = std::clamp(i, 0, w - 1);
        j = std::clamp(j, 0, h - 1);
        return heights.rgba[(size_t(j) * w + i) * 4] / 255.0f;
    };
    const float du = (height(x + 1, y) - height(x - 1, y)) / 2;
    const float dv = (height(x, y + 1) - height(x, y - 1)) / 2;
    return glm::normalize(glm::vec3(-strength * du, strength * dv, 1));
}

// 15's normal map from the formula as an 8-bit file holds it: n / 2 + 0.5 in 255 steps.
inline img::Image normal_map_reference(const ImageData& heights, float strength) {
    img::Image out = img::Image::filled(int(heights.width), int(heights.height), {});
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            const glm::vec3 e = reference_normal(heights, strength, x, y) * 0.5f + 0.5f;
            out.at(x, y) = {uint8_t(std::lround(e.x * 255)), uint8_t(std::lround(e.y * 255)),
                            uint8_t(std::lround(e.z * 255)), 255};
        }
    return out;
}

// A normal map a sample wrote out (--output-normal-map) is 15's of `heights`, every texel within
// 1/255.
inline void expect_written_map(const ImageData& written, const ImageData& heights) {
    ASSERT_EQ(written.width, heights.width);
    ASSERT_EQ(written.height, heights.height);
    img::Image image = img::Image::filled(int(heights.width), int(heights.height), {});
    std::memcpy(image.pixels.data(), written.rgba.data(), written.rgba.size());
    const img::DiffReport d = img::diff(image, normal_map_reference(heights, maps::kStrength), 1);
    EXPECT_EQ(d.over_tolerance, 0u) << d.describe();
}

// x rounded to the nearest 16-bit float (ties to even), as a store to an RGBA16F image rounds:
// 11 significant bits, or steps of 2^-24 below the smallest normal, 2^-14.
inline float to_half(float x) {
    if (x == 0.0f)
        return x;
    int e = 0;
    std::frexp(x, &e); // x = m 2^e with 0.5 <= |m| < 1
    const int step = std::max(e - 11, -24);
    return std::ldexp(std::nearbyint(std::ldexp(x, -step)), step);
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
    return {read_asset(maps::kColorMap), true, false};
}
inline oracle::CpuTexture data_map(const std::string& name) {
    return {read_asset(name), true, false};
}
// The normal map 16-18 light with, computed here from the height map: 15's formula in floats,
// n / 2 + 0.5 stored in lit::kNormalMapFormat's 16-bit floats (so a flat texel is exactly 0.5).
inline oracle::CpuTexture computed_normal_map(const ImageData& heights,
                                              float strength = maps::kStrength) {
    std::vector<glm::vec4> texels;
    for (int y = 0; y < int(heights.height); ++y)
        for (int x = 0; x < int(heights.width); ++x) {
            const glm::vec3 e = reference_normal(heights, strength, x, y) * 0.5f + 0.5f;
            texels.emplace_back(to_half(e.x), to_half(e.y), to_half(e.z), 1.0f);
        }
    return {heights.width, heights.height, std::move(texels), maps::kNormalSampler};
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
        // The colour map is the surface's colour: ambient and diffuse.
        texel_material.ambient *= glm::vec3(sample(maps->ambient).r) * sample(maps->color);
        texel_material.diffuse *= sample(maps->color);
        texel_material.specular *= glm::vec3(sample(maps->specular).r);
        return oracle::lighting(light, texel_material, terms, lit_surface, eye);
    };
}

} // namespace lit::test
