// 17_specular_map: with the specular term alone, texels whose specular map is 0 carry no light
// at all, though the highlight covers them; where the map is 1 the term is the oracle's.
#include "maps_case.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;
namespace fs = std::filesystem;

namespace {

const oracle::Terms kSpecularOnly{false, false, true};

struct Render {
    img::Image frame;
    ImageData normals; // the normal map as the sample wrote it out
};

Render render_with(const std::string& tag, std::vector<std::string> args) {
    const fs::path out = artifact_dir(LIT_SAMPLE_ID) / (tag + "-normals.png");
    fs::remove(out);
    args = args + std::vector<std::string>{"--output-normal-map", out.string()};
    Render r{render(LIT_SAMPLE_ID, tag, args, "320x240"), {}};
    if (fs::exists(out))
        r.normals = read_image(out);
    else
        ADD_FAILURE() << tag << ": no normal map at " << out;
    return r;
}

// The oracle's frame, lit with its own normal map of the bundled heights and with the specular map
// or not.
oracle::Expected expect_frame(const Render& r, bool specular_map, const oracle::Terms& terms) {
    auto m = std::make_shared<Maps>();
    m->color = color_map();
    m->normal = computed_normal_map(read_asset(maps::kHeightMap));
    if (specular_map)
        m->specular = data_map(maps::kSpecularMap);
    static const MeshData plane = maps::plane();
    const OrbitCamera camera = maps::camera();
    return oracle::expect(camera, full_frame(r.frame), r.frame.width, r.frame.height, {{&plane}},
                          equation_with_maps(to_oracle(maps::light()), to_oracle(maps::material()),
                                             terms, camera.eye(), m));
}

int brightest(img::Rgba c) {
    return std::max({c.r, c.g, c.b});
}

} // namespace

TEST(SpecularMap, MaskedTexelsCarryNoSpecularEnergy) {
    const Render r =
        render_with("specular", set("ambient_term", false) + set("diffuse_term", false));
    ASSERT_FALSE(r.frame.empty());
    expect_written_map(r.normals, read_asset(maps::kHeightMap));
    const oracle::Expected masked = expect_frame(r, true, kSpecularOnly);
    oracle::expect_agreement(r.frame, masked, "specular", artifact_dir(LIT_SAMPLE_ID));

    // Per pixel, the specular map as the GPU samples it there (mip levels and filtering
    // included): 0 exactly where every texel it blends is grout or bevel.
    const oracle::CpuTexture map = data_map(maps::kSpecularMap);
    const oracle::Expected unmasked = expect_frame(r, false, kSpecularOnly);
    size_t zero = 0, zero_but_lit_without_map = 0, one = 0, dark = 0;
    for (int y = 0; y < r.frame.height; ++y)
        for (int x = 0; x < r.frame.width; ++x) {
            const oracle::Pixel& p = masked.at(x, y);
            if (p.object < 0 || !p.interior)
                continue;
            const float s = map.sample(p.surface.uv, p.surface.duv_dx, p.surface.duv_dy).r;
            const img::Rgba got = r.frame.at(x, y);
            if (s == 0.0f) {
                ++zero;
                if (brightest(to_rgba8(unmasked.at(x, y).color)) > 8)
                    ++zero_but_lit_without_map;
                if (brightest(got) != 0 && ++dark <= 5)
                    ADD_FAILURE() << "pixel (" << x << ", " << y << ") has specular map 0 but is "
                                  << img::to_string(got);
            } else if (s == 1.0f) {
                ++one;
                const img::Rgba want = to_rgba8(unmasked.at(x, y).color);
                EXPECT_LE(std::abs(got.r - want.r), 2) << x << ", " << y;
                EXPECT_LE(std::abs(got.g - want.g), 2) << x << ", " << y;
            }
        }
    EXPECT_EQ(dark, 0u) << "of " << zero << " pixels with specular map 0";
    // The case must be able to fail: the unmasked highlight reaches many of those pixels, and
    // many pixels are fully shiny.
    EXPECT_GT(zero_but_lit_without_map, 500u);
    EXPECT_GT(one, 2000u);
}

TEST(SpecularMap, FullFrameMapOffAndSpecularTermOff) {
    const Render on = render_with("default", {});
    ASSERT_FALSE(on.frame.empty());
    oracle::expect_agreement(on.frame, expect_frame(on, true, {}), "default",
                             artifact_dir(LIT_SAMPLE_ID));
    const Render off = render_with("map-off", set("specular_map", false));
    ASSERT_FALSE(off.frame.empty());
    oracle::expect_agreement(off.frame, expect_frame(off, false, {}), "map-off",
                             artifact_dir(LIT_SAMPLE_ID));
    const Render dull = render_with("no-specular", set("specular_term", false));
    ASSERT_FALSE(dull.frame.empty());
    oracle::expect_agreement(dull.frame, expect_frame(dull, true, {.specular = false}),
                             "no-specular", artifact_dir(LIT_SAMPLE_ID));
}

TEST(SpecularMap, Help) {
    expect_parameters(
        LIT_SAMPLE_ID,
        {"light_position", "shininess", "material_specular", "specular_map", "specular_term"},
        {"M", "1", "2", "3", "Left"});
}
