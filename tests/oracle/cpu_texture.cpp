#include "cpu_texture.hpp"

#include <algorithm>
#include <cmath>

namespace lit::oracle {

namespace {

float srgb_to_linear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

} // namespace

CpuTexture::CpuTexture(const ImageData& pixels, bool mipmaps, bool srgb, const SamplerDesc& sampler)
    : sampler_(sampler) {
    for (const ImageData& img : mipmaps ? mip_chain(pixels) : std::vector<ImageData>{pixels}) {
        Level& level = levels_.emplace_back(Level{img.width, img.height, {}});
        level.texels.reserve(size_t(img.width) * img.height);
        for (size_t i = 0; i < img.rgba.size(); i += 4) {
            const uint8_t* p = &img.rgba[i];
            glm::vec4 c{p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f};
            if (srgb)
                c = {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b), c.a};
            level.texels.push_back(c);
        }
    }
}

CpuTexture::CpuTexture(uint32_t width, uint32_t height, std::vector<glm::vec4> texels,
                       const SamplerDesc& sampler)
    : levels_{Level{width, height, std::move(texels)}}, sampler_(sampler) {}

glm::vec4 CpuTexture::texel(uint32_t level, int x, int y) const {
    const Level& img = levels_[level];
    const int w = int(img.width), h = int(img.height);
    if (sampler_.address == VK_SAMPLER_ADDRESS_MODE_REPEAT) {
        x = ((x % w) + w) % w;
        y = ((y % h) + h) % h;
    } else { // clamp to edge
        x = std::clamp(x, 0, w - 1);
        y = std::clamp(y, 0, h - 1);
    }
    return img.texels[size_t(y) * img.width + size_t(x)];
}

glm::vec4 CpuTexture::filtered(uint32_t level, glm::vec2 uv, VkFilter filter) const {
    const Level& img = levels_[level];
    const glm::vec2 size{float(img.width), float(img.height)};
    if (filter == VK_FILTER_NEAREST) {
        const glm::ivec2 i{int(std::floor(uv.x * size.x)), int(std::floor(uv.y * size.y))};
        return texel(level, i.x, i.y);
    }
    // Texel centres sit at half-integer coordinates.
    const glm::vec2 p = uv * size - 0.5f;
    const glm::ivec2 i{int(std::floor(p.x)), int(std::floor(p.y))};
    const glm::vec2 f = p - glm::floor(p);
    return glm::mix(glm::mix(texel(level, i.x, i.y), texel(level, i.x + 1, i.y), f.x),
                    glm::mix(texel(level, i.x, i.y + 1), texel(level, i.x + 1, i.y + 1), f.x), f.y);
}

float CpuTexture::lod(glm::vec2 duv_dx, glm::vec2 duv_dy) const {
    const glm::vec2 size{float(levels_[0].width), float(levels_[0].height)};
    // The scale factor: the longer of the two pixel steps, in texels of level 0.
    const float rho = std::max(glm::length(duv_dx * size), glm::length(duv_dy * size));
    return std::log2(std::max(rho, 1e-20f));
}

glm::vec4 CpuTexture::sample(glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy) const {
    return sample_lod(uv, lod(duv_dx, duv_dy));
}

glm::vec4 CpuTexture::sample_lod(glm::vec2 uv, float lambda) const {
    const float max_level = sampler_.use_mipmaps ? float(levels_.size() - 1) : 0.0f;
    // Magnification below level 0's footprint, minification above (the sampler uses the same
    // filter for both, as lit::make_sampler does).
    const float d = std::clamp(lambda, 0.0f, max_level);
    if (sampler_.mipmap == VK_SAMPLER_MIPMAP_MODE_NEAREST || d == max_level) {
        const uint32_t level = sampler_.mipmap == VK_SAMPLER_MIPMAP_MODE_NEAREST
                                   ? uint32_t(std::max(0.0f, std::ceil(d + 0.5f) - 1.0f))
                                   : uint32_t(d);
        return filtered(std::min(level, uint32_t(max_level)), uv, sampler_.filter);
    }
    const uint32_t lo = uint32_t(std::floor(d));
    const float t = d - float(lo);
    return glm::mix(filtered(lo, uv, sampler_.filter), filtered(lo + 1, uv, sampler_.filter), t);
}

} // namespace lit::oracle
