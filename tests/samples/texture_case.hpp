// What the textured sample tests (12 onwards) share: the expected colour of texture x lighting
// at each pixel, as a range that covers what the GPU may differ in and the equation may not.
//
// The GPU's level of detail is an approximation: derivatives are taken once per 2x2 quad, not
// per pixel, and implementations may approximate the scale factor's length and log2. So a
// pixel of a mipmapped texture is accepted when it is the lighting times the texel sampled at
// some level of detail within `lod_slack` of the exact one (and at the uv, give or take
// `uv_slack` texels, for the rasterizer's interpolation). Everything else, the texel's
// position, the filter inside a level, the lighting and the product, must be exact to 2/255.
#pragma once

#include "cpu_texture.hpp"
#include "lighting_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lit::test {

struct TextureCheck {
    size_t compared = 0, outside = 0;
    int worst = 0, worst_x = -1, worst_y = -1; // how far outside the range (1/255), and where
    double fraction_within() const { return compared ? 1.0 - double(outside) / compared : 0.0; }
};

// Compares the pixels of `frame` that `albedo_object` covers (interior pixels of `lit`, the
// oracle's lighting without the texture) with lit.color x texture.
inline TextureCheck check_textured(const img::Image& frame, const oracle::Expected& lit,
                                   const oracle::CpuTexture& texture, int albedo_object,
                                   float lod_slack, float uv_slack = 0.05f) {
    TextureCheck out;
    const float texel = 1.0f / 256.0f; // uv per texel of level 0 (every bundled texture)
    for (int y = 0; y < lit.height; ++y)
        for (int x = 0; x < lit.width; ++x) {
            const oracle::Pixel& p = lit.at(x, y);
            if (p.object != albedo_object || !p.interior)
                continue;
            const float lod = texture.lod(p.surface.duv_dx, p.surface.duv_dy);
            std::vector<float> lods{lod - lod_slack, lod, lod + lod_slack};
            // Trilinear colour is linear in the lod between whole levels: its extremes over the
            // interval lie at the ends or at the whole levels inside it.
            for (float l = std::ceil(lod - lod_slack); l < lod + lod_slack; l += 1.0f)
                lods.push_back(l);
            glm::vec3 lo(1e9f), hi(-1e9f);
            const float e = uv_slack * texel;
            const glm::vec2 offsets[5] = {{0, 0}, {e, 0}, {-e, 0}, {0, e}, {0, -e}};
            for (float l : lods)
                for (glm::vec2 o : offsets) {
                    const glm::vec3 c = glm::clamp(
                        p.color * glm::vec3(texture.sample_lod(p.surface.uv + o, l)), 0.0f, 1.0f);
                    lo = glm::min(lo, c);
                    hi = glm::max(hi, c);
                }
            const img::Rgba got = frame.at(x, y), a = to_rgba8(lo), b = to_rgba8(hi);
            const int g[3] = {got.r, got.g, got.b}, l8[3] = {a.r, a.g, a.b},
                      h8[3] = {b.r, b.g, b.b};
            int off = 0;
            for (int c = 0; c < 3; ++c)
                off = std::max({off, l8[c] - g[c], g[c] - h8[c]});
            ++out.compared;
            if (off > 2)
                ++out.outside;
            if (off > out.worst)
                out.worst = off, out.worst_x = x, out.worst_y = y;
        }
    return out;
}

inline std::string describe(const TextureCheck& c) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "%.2f%% of %zu textured pixels within 2/255 of texel x lighting; worst %d/255 "
                  "outside at (%d, %d)",
                  100.0 * c.fraction_within(), c.compared, c.worst, c.worst_x, c.worst_y);
    return buf;
}

} // namespace lit::test
