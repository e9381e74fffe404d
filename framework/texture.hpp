// Sampled textures: an image file (or generated pixels) uploaded with its full mip chain.
#pragma once

#include "image_io.hpp"
#include "resources.hpp"

namespace lit {

struct SamplerDesc {
    VkFilter filter = VK_FILTER_LINEAR; // magnification and minification
    VkSamplerMipmapMode mipmap = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    VkSamplerAddressMode address = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    bool use_mipmaps = true; // false: always sample level 0
};

UniqueSampler make_sampler(const Context& ctx, const SamplerDesc& desc = {});

// Level 0 is `base`; each next level halves each side (down to 1) and averages 2x2 texels.
// Built on the CPU, so a test's reference can sample exactly the texels the GPU samples.
std::vector<ImageData> mip_chain(const ImageData& base);

struct TextureDesc {
    bool mipmaps = true;
    bool srgb = false; // colour maps authored in sRGB; data maps (normal, height, masks) are not
};

// A shader-readable image in SHADER_READ_ONLY_OPTIMAL layout. The upload is submitted, not
// waited for (Context::submit): the framework waits after the sample's setup; anything else
// calls ctx.wait_submitted() before it destroys the image.
Image make_texture(const Context& ctx, const ImageData& pixels, const TextureDesc& desc = {});

// Copies mip level 0 of an RGBA8 or RGBA16F image back to the CPU as 8-bit RGBA (16-bit floats
// clamped to [0, 1] and rounded to the nearest of 255 steps, as an 8-bit UNORM store would), for
// a sample that writes a computed texture out. One-off work after the frames: it waits for the
// device. `layout` is the image's layout now, and it is left in it.
ImageData download(const Context& ctx, const Image& image, VkImageLayout layout);

} // namespace lit
