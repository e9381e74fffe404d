// 18_ambient_map: the ambient-only frame is ambient map x ambient_light x ambient_material per
// pixel, within 1/255; with the map off it is one colour; and the full frame, with all four
// maps, agrees with the oracle.
#include "maps_case.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kAmbientOnly =
    set("diffuse_term", false) + set("specular_term", false);

oracle::Expected expect_ambient(const img::Image& frame, const PointLight& light,
                                const Material& material, bool ambient_map) {
    auto m = std::make_shared<Maps>();
    m->color = color_map(); // the surface's colour scales the ambient term too
    if (ambient_map)
        m->ambient = data_map(maps::kAmbientMap);
    static const MeshData plane = maps::plane();
    const OrbitCamera camera = maps::camera();
    return oracle::expect(camera, full_frame(frame), frame.width, frame.height, {{&plane}},
                          equation_with_maps(to_oracle(light), to_oracle(material),
                                             {true, false, false}, camera.eye(), m));
}

} // namespace

TEST(AmbientMap, AmbientOnlyFrameIsMapTimesLightTimesMaterial) {
    const img::Image frame = render(LIT_SAMPLE_ID, "ambient", kAmbientOnly, "320x240");
    ASSERT_FALSE(frame.empty());
    const oracle::Expected expected = expect_ambient(frame, maps::light(), maps::material(), true);
    oracle::expect_agreement(frame, expected, "ambient", artifact_dir(LIT_SAMPLE_ID), 1);
    // The map must show: without it, the oracle differs on the grout.
    const oracle::Expected plain = expect_ambient(frame, maps::light(), maps::material(), false);
    const img::DiffReport d = img::diff(frame, plain.image(glm::vec3(0.0f)), 4,
                                        [&](int x, int y) { return plain.at(x, y).interior; });
    EXPECT_GT(d.over_tolerance, 1000u) << d.describe();
}

TEST(AmbientMap, ColouredLightAndMapOff) {
    PointLight light = maps::light();
    Material material = maps::material();
    light.ambient = {0.9f, 0.6f, 0.3f};
    material.ambient = {0.5f, 0.8f, 1.0f};
    const auto colours =
        set("light_ambient", light.ambient) + set("material_ambient", material.ambient);
    const img::Image frame = render(LIT_SAMPLE_ID, "coloured", kAmbientOnly + colours, "320x240");
    ASSERT_FALSE(frame.empty());
    oracle::expect_agreement(frame, expect_ambient(frame, light, material, true), "coloured",
                             artifact_dir(LIT_SAMPLE_ID), 1);
    const img::Image off = render(LIT_SAMPLE_ID, "map-off",
                                  kAmbientOnly + colours + set("ambient_map", false), "320x240");
    ASSERT_FALSE(off.empty());
    oracle::expect_agreement(off, expect_ambient(off, light, material, false), "map-off",
                             artifact_dir(LIT_SAMPLE_ID), 1);
}

// The whole equation with all four maps, and with the ambient term off.
TEST(AmbientMap, FullFrameWithAllMaps) {
    auto m = std::make_shared<Maps>();
    m->color = color_map();
    m->normal = computed_normal_map(read_asset(maps::kHeightMap));
    m->specular = data_map(maps::kSpecularMap);
    m->ambient = data_map(maps::kAmbientMap);
    static const MeshData plane = maps::plane();
    const OrbitCamera camera = maps::camera();
    for (const bool ambient : {true, false}) {
        const std::string tag = ambient ? "default" : "no-ambient";
        const fs::path out = artifact_dir(LIT_SAMPLE_ID) / (tag + "-normals.png");
        fs::remove(out);
        const img::Image frame =
            render(LIT_SAMPLE_ID, tag,
                   set("ambient_term", ambient) +
                       std::vector<std::string>{"--output-normal-map", out.string()},
                   "320x240");
        ASSERT_FALSE(frame.empty());
        ASSERT_TRUE(fs::exists(out));
        expect_written_map(read_image(out), read_asset(maps::kHeightMap));
        oracle::expect_agreement(
            frame,
            oracle::expect(camera, full_frame(frame), frame.width, frame.height, {{&plane}},
                           equation_with_maps(to_oracle(maps::light()), to_oracle(maps::material()),
                                              {.ambient = ambient}, camera.eye(), m)),
            tag, artifact_dir(LIT_SAMPLE_ID));
    }
}

TEST(AmbientMap, Help) {
    expect_parameters(LIT_SAMPLE_ID,
                      {"light_ambient", "material_ambient", "ambient_map", "ambient_term"},
                      {"M", "1", "2", "3"});
}
