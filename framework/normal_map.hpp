// A height map's tangent-space normal map, computed once on the GPU by the compute shader of
// 15_bump_to_normal, for the samples that light with it.
#pragma once

#include "image_io.hpp"
#include "params.hpp"
#include "resources.hpp"

#include <string>

namespace lit {

// The format of a computed normal map. It holds the usual encoding map = n / 2 + 0.5, so shaders
// decode n = 2 map - 1 as for any normal map, but with 16-bit floats: 0.5 is stored exactly, so a
// flat texel decodes to exactly (0, 0, 1). 8-bit UNORM would store 0.5 as 128 / 255, a lean of
// 0.3 degrees that a sharp highlight makes visible.
inline constexpr VkFormat kNormalMapFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

// Uploads `heights` (red channel) and runs shaders/15_bump_to_normal.comp over it with
// `strength`: a kNormalMapFormat image of the same size holding n / 2 + 0.5, in
// SHADER_READ_ONLY_OPTIMAL layout, with one mip level. One-off work, for setup(), submitted and
// not waited for, as make_texture. lit::download reads it back as 8-bit RGBA.
Image make_normal_map(const Context& ctx, const ImageData& heights, float strength);

// The options of a sample that computes a normal map: --height-map, the height map
// to compute it from (by default `default_heights` under asset_dir()), and --output-normal-map,
// where to write the map after the last frame (8-bit, n / 2 + 0.5).
class NormalMapOptions {
public:
    explicit NormalMapOptions(std::string default_heights)
        : default_heights_(std::move(default_heights)) {}

    void declare(Params& params);
    // Checks that the output can be written (before any frame) and reads the height map.
    ImageData heights() const;
    // Its normal map, computed with make_normal_map.
    Image make(const Context& ctx, float strength) const;
    // Writes `normals` out, if --output-normal-map was given.
    void write(const Context& ctx, const Image& normals) const;

private:
    std::string default_heights_, height_path_, output_path_;
};

} // namespace lit
