// Texture sampling on the CPU, written from the Vulkan specification's rules (level of detail
// from the screen-space derivatives, nearest or linear between mip levels, bilinear filtering
// with texel centres at +0.5, repeat or clamp-to-edge addressing), for oracles of textured
// samples. It samples the same mip chain the GPU was given (lit::mip_chain).
#pragma once

#include "image_io.hpp"
#include "texture.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace lit::oracle {

class CpuTexture {
public:
    // As lit::make_texture(pixels, {mipmaps, srgb}) and lit::make_sampler(sampler) set it up.
    CpuTexture(const ImageData& pixels, bool mipmaps, bool srgb, const SamplerDesc& sampler = {});
    // One level of floating-point texels (row-major, width x height), sampled as stored: as a
    // float image such as lit::kNormalMapFormat holds them.
    CpuTexture(uint32_t width, uint32_t height, std::vector<glm::vec4> texels,
               const SamplerDesc& sampler = {});

    // texture(sampler2D, uv) in a fragment shader whose uv changes by duv_dx, duv_dy per pixel.
    glm::vec4 sample(glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy) const;
    // textureLod(sampler2D, uv, lod).
    glm::vec4 sample_lod(glm::vec2 uv, float lod) const;
    // texelFetch: one texel of one level, decoded (sRGB to linear when srgb), no filtering.
    glm::vec4 texel(uint32_t level, int x, int y) const;

    // The level of detail the GPU computes for these derivatives (before clamping).
    float lod(glm::vec2 duv_dx, glm::vec2 duv_dy) const;
    uint32_t levels() const { return uint32_t(levels_.size()); }

private:
    glm::vec4 filtered(uint32_t level, glm::vec2 uv, VkFilter filter) const;

    // Each level decoded once (8-bit to [0, 1], sRGB to linear): filtering blends decoded texels.
    struct Level {
        uint32_t width = 0, height = 0;
        std::vector<glm::vec4> texels;
    };
    std::vector<Level> levels_;
    SamplerDesc sampler_;
};

} // namespace lit::oracle
