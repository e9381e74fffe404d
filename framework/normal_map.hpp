// A height map's tangent-space normal map, computed once on the GPU by the compute shader of
// 15_bump_to_normal, for the samples that light with it.
#pragma once

#include "image_io.hpp"
#include "resources.hpp"

namespace lit {

// Uploads `heights` (red channel), runs shaders/15_bump_to_normal.comp over it with `strength`,
// and waits for the result: an RGBA8 image of the same size holding n / 2 + 0.5, in
// SHADER_READ_ONLY_OPTIMAL layout, with one mip level. One-off work, for setup().
Image make_normal_map(const Context& ctx, const ImageData& heights, float strength);

} // namespace lit
