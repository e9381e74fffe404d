// 12_texture_mapping: every floor pixel is the oracle's lighting times the texel the oracle
// samples there by Vulkan's rules (bilinear within a level, the mip level from the screen
// derivatives of the texture coordinates), for each filter and for both textures; and the
// filters are told apart, so the check sees which one the sample used.
#include "harness.hpp"
#include "scene.hpp"
#include "texture_case.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;

namespace {

// The GPU's level of detail may differ from the exact one by this much (see texture_case.hpp):
// a quarter level covers lavapipe's per-quad derivatives on this floor, where a pixel's
// neighbour in the quad sees the texture minified by a few percent more or less.
constexpr float kLodSlack = 0.25f;
const std::string kSize = "200x150";

oracle::CpuTexture texture(const std::string& file, int filter) {
    return oracle::CpuTexture(read_image(std::filesystem::path(LIT_SOURCE_ASSET_DIR) / file), true,
                              false, texture_mapping::sampler(filter));
}

oracle::Expected lighting_of(const img::Image& frame, const MeshData& floor, const PointLight& l) {
    const OrbitCamera camera = texture_mapping::camera();
    return oracle::expect(
        camera, full_frame(frame), frame.width, frame.height, {{&floor}},
        oracle::equation(to_oracle(l), to_oracle(texture_mapping::material()), {}, camera.eye()));
}

TextureCheck check(const std::string& tag, const std::vector<std::string>& args, int filter,
                   bool checker, const PointLight& light = texture_mapping::light()) {
    const img::Image frame = render(LIT_SAMPLE_ID, tag, args, kSize);
    EXPECT_FALSE(frame.empty());
    if (frame.empty())
        return {};
    const MeshData floor = texture_mapping::floor();
    const oracle::Expected lit = lighting_of(frame, floor, light);
    const TextureCheck result = check_textured(
        frame, lit, texture(checker ? texture_mapping::kChecker : texture_mapping::kTiles, filter),
        0, kLodSlack);
    std::printf("[texture] %s: %s\n", tag.c_str(), describe(result).c_str());
    EXPECT_GE(result.fraction_within(), 0.995) << tag << ": " << describe(result);
    EXPECT_GT(result.compared, 10000u) << tag << ": the floor should fill most of the frame";
    return result;
}

// Where the view minifies: pixels whose exact level of detail is above `lod`.
size_t minified(const img::Image& frame, int filter, float lod) {
    const MeshData floor = texture_mapping::floor();
    const oracle::Expected lit = lighting_of(frame, floor, texture_mapping::light());
    const oracle::CpuTexture tex = texture(texture_mapping::kTiles, filter);
    size_t n = 0;
    for (const oracle::Pixel& p : lit.pixels)
        if (p.object == 0 && p.interior && tex.lod(p.surface.duv_dx, p.surface.duv_dy) > lod)
            ++n;
    return n;
}

} // namespace

TEST(TextureMapping, TrilinearTilesAndHelp) {
    check("trilinear", {}, texture_mapping::Trilinear, false);
    expect_parameters(LIT_SAMPLE_ID,
                      {"filter", "uv_checker", "light_position", "material_specular"},
                      {"F", "C", "Left", "Right", "Up", "Down", "PageUp", "PageDown"});
}

TEST(TextureMapping, ViewExercisesTheMipLevels) {
    // The view is chosen so that the floor spans more than two mip levels, from about level 0
    // near the camera to beyond level 3 at the far edge: otherwise the trilinear check would
    // not test level selection.
    const img::Image frame = render(LIT_SAMPLE_ID, "levels", {}, kSize);
    ASSERT_FALSE(frame.empty());
    const size_t all = minified(frame, texture_mapping::Trilinear, -100.0f);
    EXPECT_GT(minified(frame, texture_mapping::Trilinear, 3.0f), 1000u) << "far pixels";
    EXPECT_GT(all - minified(frame, texture_mapping::Trilinear, 1.0f), 1000u) << "near pixels";

    // Exactly at the oracle's level of detail most pixels already match; the slack is for the
    // rest, where the GPU's per-quad derivatives differ.
    const MeshData floor = texture_mapping::floor();
    const TextureCheck exact =
        check_textured(frame, lighting_of(frame, floor, texture_mapping::light()),
                       texture(texture_mapping::kTiles, texture_mapping::Trilinear), 0, 0.0f);
    std::printf("at the exact level of detail: %s\n", describe(exact).c_str());
}

TEST(TextureMapping, NearestAndBilinear) {
    check("nearest", {"--set", "filter=0"}, texture_mapping::Nearest, false);
    check("bilinear", {"--set", "filter=1"}, texture_mapping::Bilinear, false);
}

TEST(TextureMapping, FiltersAreToldApart) {
    // The trilinear frame does not pass as level-0 bilinear, nor the bilinear as trilinear:
    // where the floor is minified the two differ far beyond the tolerance.
    const img::Image tri = render(LIT_SAMPLE_ID, "apart-trilinear", {}, kSize);
    const img::Image bi = render(LIT_SAMPLE_ID, "apart-bilinear", {"--set", "filter=1"}, kSize);
    ASSERT_FALSE(tri.empty() || bi.empty());
    const MeshData floor = texture_mapping::floor();
    const oracle::Expected lit = lighting_of(tri, floor, texture_mapping::light());
    const TextureCheck a = check_textured(
        tri, lit, texture(texture_mapping::kTiles, texture_mapping::Bilinear), 0, kLodSlack);
    const TextureCheck b = check_textured(
        bi, lit, texture(texture_mapping::kTiles, texture_mapping::Trilinear), 0, kLodSlack);
    std::printf("trilinear frame as bilinear: %s\nbilinear frame as trilinear: %s\n",
                describe(a).c_str(), describe(b).c_str());
    EXPECT_LT(a.fraction_within(), 0.9);
    EXPECT_LT(b.fraction_within(), 0.9);
}

TEST(TextureMapping, UvCheckerUnderAMovedLight) {
    PointLight light = texture_mapping::light();
    light.position = {-2.0f, 1.5f, -1.0f};
    check("checker", set("uv_checker", true) + set("light_position", light.position),
          texture_mapping::Trilinear, true, light);
}

// A light under the floor lights none of its top: the diffuse term stops at the terminator, and
// what is left is the ambient term times the texel (no negative diffuse darkening it further).
TEST(TextureMapping, ALightUnderTheFloorLeavesItAmbient) {
    PointLight light = texture_mapping::light();
    light.position = {1.0f, -2.0f, 1.5f};
    check("below", set("light_position", light.position), texture_mapping::Trilinear, false, light);
}
