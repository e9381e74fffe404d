// 16_normal_mapping: a flat height map lights the frame as the geometric normal does, within
// 1/255, highlight included; with the bundled map, every pixel agrees with the oracle, which
// computes the normal map from the heights itself, stores it as the GPU does (16-bit floats)
// and applies the same tangent frame; the green convention matters.
#include "gltf.hpp"
#include "maps_case.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;
namespace fs = std::filesystem;

namespace {

const std::string kSize = "400x200"; // two 200 x 200 panels

struct Render {
    img::Image frame;
    ImageData normals; // the normal map as the sample wrote it out (8-bit, n / 2 + 0.5)
};

Render render_with(const std::string& tag, std::vector<std::string> args) {
    const fs::path out = artifact_dir(LIT_SAMPLE_ID) / (tag + "-normals.png");
    fs::remove(out);
    args = args + std::vector<std::string>{"--output-normal-map", out.string()};
    Render r{render(LIT_SAMPLE_ID, tag, args, kSize), {}};
    if (fs::exists(out))
        r.normals = read_image(out);
    else
        ADD_FAILURE() << tag << ": no normal map at " << out;
    return r;
}

// The oracle's frame of panel `panel`, lit with `maps`, of the square or of `mesh`.
oracle::Expected expect_panel(const img::Image& frame, uint32_t panel,
                              std::shared_ptr<const Maps> maps, const oracle::Terms& terms = {},
                              const MeshData* mesh = nullptr,
                              const Material& material = maps::material()) {
    static const MeshData plane = maps::plane();
    const OrbitCamera camera = maps::camera();
    return oracle::expect(camera, column(frame, panel, 2), frame.width, frame.height,
                          {{mesh ? mesh : &plane}},
                          equation_with_maps(to_oracle(maps::light()), to_oracle(material), terms,
                                             camera.eye(), std::move(maps)));
}

std::shared_ptr<Maps> colour_only() {
    auto m = std::make_shared<Maps>();
    m->color = color_map();
    return m;
}

// Lit with the oracle's normal map of the bundled height map.
std::shared_ptr<Maps> with_normals(bool green_down) {
    auto m = colour_only();
    m->normal = computed_normal_map(read_asset(maps::kHeightMap));
    m->green_down = green_down;
    return m;
}

// Pixels of the panels' interiors where the two frames differ by more than `by`.
size_t pixels_differing(const img::Image& a, const img::Image& b, const oracle::Expected& where,
                        int by) {
    return img::diff(
               a, b, by,
               [&](int x, int y) { return where.at(x, y).object >= 0 && where.at(x, y).interior; })
        .over_tolerance;
}

} // namespace

TEST(NormalMapping, FlatHeightMapIsPlainLighting) {
    const std::string flat = flat_height_map(LIT_SAMPLE_ID).string();
    const Render r = render_with("flat", {"--height-map", flat});
    ASSERT_FALSE(r.frame.empty());
    // The map written out is (0.5, 0.5, 1) in 8 bits: straight out of the surface.
    for (size_t i = 0; i < r.normals.rgba.size(); i += 4) {
        ASSERT_NEAR(r.normals.rgba[i], 127.5, 0.5);
        ASSERT_NEAR(r.normals.rgba[i + 1], 127.5, 0.5);
        ASSERT_EQ(r.normals.rgba[i + 2], 255);
    }
    // The whole frame, highlight included, is the frame lit with the geometric normal, within
    // 1/255: the map the sample lights with stores 0.5 exactly, so the flat normal decodes to
    // exactly (0, 0, 1).
    const img::Image plain =
        render(LIT_SAMPLE_ID, "flat-plain",
               std::vector<std::string>{"--height-map", flat} + set("normal_map", false), kSize);
    ASSERT_FALSE(plain.empty());
    const img::DiffReport d = img::diff(r.frame, plain, 1);
    EXPECT_EQ(d.over_tolerance, 0u) << d.describe();
    // And both panels are the oracle's plain lighting with the colour map.
    for (uint32_t panel : {0u, 1u})
        oracle::expect_agreement(r.frame, expect_panel(r.frame, panel, colour_only()),
                                 "flat-panel" + std::to_string(panel), artifact_dir(LIT_SAMPLE_ID));
}

TEST(NormalMapping, BundledMapAgreesWithTheOracle) {
    // The case covers both handednesses: the square's right half is mirrored (w = -1).
    const MeshData plane = maps::plane();
    ASSERT_TRUE(std::any_of(plane.vertices.begin(), plane.vertices.end(),
                            [](const Vertex& v) { return v.tangent.w < 0; }));
    const Render r = render_with("default", {});
    ASSERT_FALSE(r.frame.empty());
    ASSERT_EQ(r.normals.width, 256u);
    expect_written_map(r.normals, read_asset(maps::kHeightMap)); // the texels lit with

    const oracle::Expected mapped = expect_panel(r.frame, 0, with_normals(false));
    oracle::expect_agreement(r.frame, mapped, "default-mapped", artifact_dir(LIT_SAMPLE_ID));
    // The right panel keeps the geometric normal.
    const oracle::Expected plain = expect_panel(r.frame, 1, colour_only());
    oracle::expect_agreement(r.frame, plain, "default-geometric", artifact_dir(LIT_SAMPLE_ID));
    // And the map changes what the left panel shows: the oracle's plain lighting there would
    // disagree on many pixels.
    const oracle::Expected plain_left = expect_panel(r.frame, 0, colour_only());
    EXPECT_GT(pixels_differing(r.frame, plain_left.image(glm::vec3(0.0f)), plain_left, 8), 2000u);
}

// A height map whose sides are no multiple of the compute shader's workgroup (8 x 8): the
// dispatch covers the last row and column too. A diagonal ramp, so every texel slopes.
TEST(NormalMapping, AnOddSizedHeightMapIsComputedToItsEdges) {
    const fs::path ramp = artifact_dir(LIT_SAMPLE_ID) / "height-ramp.png";
    img::Image heights = img::Image::filled(37, 23, {});
    for (int y = 0; y < heights.height; ++y)
        for (int x = 0; x < heights.width; ++x) {
            const uint8_t v = uint8_t(5 * x + 3 * y);
            heights.at(x, y) = {v, v, v, 255};
        }
    img::save(heights, ramp);
    const Render r = render_with("ramp", {"--height-map", ramp.string()});
    ASSERT_FALSE(r.frame.empty());
    expect_written_map(r.normals, read_image(ramp));
}

// Each term switched off, in the mapped panel and the geometric one.
TEST(NormalMapping, TermsSwitchedOff) {
    for (const std::string term : {"ambient_term", "diffuse_term", "specular_term"}) {
        const oracle::Terms terms = to_oracle(all_but(term));
        const Render r = render_with("no-" + term, set(term, false));
        ASSERT_FALSE(r.frame.empty());
        oracle::expect_agreement(r.frame, expect_panel(r.frame, 0, with_normals(false), terms),
                                 "no-" + term + "-mapped", artifact_dir(LIT_SAMPLE_ID));
        oracle::expect_agreement(r.frame, expect_panel(r.frame, 1, colour_only(), terms),
                                 "no-" + term + "-geometric", artifact_dir(LIT_SAMPLE_ID));
    }
}

// A low shininess widens the highlight past where the mapped normals turn from the light, where
// the specular term stops with the diffuse one.
TEST(NormalMapping, ALowShininessStopsAtTheTerminator) {
    Material material = maps::material();
    material.shininess = 4.0f;
    const Render r = render_with("shininess-4", set("shininess", material.shininess));
    ASSERT_FALSE(r.frame.empty());
    for (uint32_t panel : {0u, 1u})
        oracle::expect_agreement(
            r.frame,
            expect_panel(r.frame, panel, panel == 0 ? with_normals(false) : colour_only(), {},
                         nullptr, material),
            "shininess-4-panel" + std::to_string(panel), artifact_dir(LIT_SAMPLE_ID));
}

TEST(NormalMapping, FlippingGreenChangesTheFrame) {
    const Render up = render_with("green-up", {});
    const Render down = render_with("green-down", set("flip_green", true));
    ASSERT_FALSE(up.frame.empty());
    ASSERT_FALSE(down.frame.empty());
    const oracle::Expected flipped = expect_panel(down.frame, 0, with_normals(true));
    oracle::expect_agreement(down.frame, flipped, "green-down", artifact_dir(LIT_SAMPLE_ID));
    EXPECT_GT(pixels_differing(up.frame, down.frame, flipped, 8), 1000u)
        << "reading green the other way should relight the bevels along v";
    // Off, the left panel is lit with the geometric normal.
    const img::Image off = render(LIT_SAMPLE_ID, "off", set("normal_map", false), kSize);
    oracle::expect_agreement(off, expect_panel(off, 0, colour_only()), "off",
                             artifact_dir(LIT_SAMPLE_ID));
}

TEST(NormalMapping, TangentsAreMadePerpendicularToTheNormal) {
    // The square with every tangent leaning far out of the surface, as tangents computed for
    // other normals (before smoothing, say) can: the tangent frame must take the normal's
    // component out (Gram-Schmidt), and the oracle does. Left in, it would tilt every bevel's
    // normal towards or away from N.
    MeshData leaning = maps::plane();
    for (Vertex& v : leaning.vertices)
        v.tangent = glm::vec4(glm::vec3(v.tangent) + 0.8f * v.normal, v.tangent.w);
    const fs::path model = artifact_dir(LIT_SAMPLE_ID) / "leaning-tangents.gltf";
    save_gltf(model, leaning, "leaning tangents");
    const img::Image frame = render(LIT_SAMPLE_ID, "leaning", {"--model", model.string()}, kSize);
    ASSERT_FALSE(frame.empty());
    oracle::expect_agreement(frame, expect_panel(frame, 0, with_normals(false), {}, &leaning),
                             "leaning", artifact_dir(LIT_SAMPLE_ID));
    // Made perpendicular, the tangents are the square's own: the frame is the default one.
    const img::Image square = render(LIT_SAMPLE_ID, "square", {}, kSize);
    ASSERT_FALSE(square.empty());
    const img::DiffReport d = img::diff(frame, square, 1);
    EXPECT_EQ(d.over_tolerance, 0u) << d.describe();
}

// A curved model: the normals and tangents interpolated across a coarse sphere's facets are
// shorter than unit, and the shader normalizes them (the square's are unit everywhere). Both
// panels: the mapped normal and the geometric one.
TEST(NormalMapping, ACurvedModelAgreesWithTheOracle) {
    const MeshData sphere = make_sphere(0.9f, 12, 6);
    const fs::path model = artifact_dir(LIT_SAMPLE_ID) / "coarse-sphere.gltf";
    save_gltf(model, sphere, "coarse sphere");
    const img::Image frame = render(LIT_SAMPLE_ID, "sphere", {"--model", model.string()}, kSize);
    ASSERT_FALSE(frame.empty());
    oracle::expect_agreement(frame, expect_panel(frame, 0, with_normals(false), {}, &sphere),
                             "sphere-mapped", artifact_dir(LIT_SAMPLE_ID));
    oracle::expect_agreement(frame, expect_panel(frame, 1, colour_only(), {}, &sphere),
                             "sphere-geometric", artifact_dir(LIT_SAMPLE_ID));
}

TEST(NormalMapping, WhatTheLoaderMadeUpIsSaid) {
    // The square without its tangents: lit with generated ones, and the sample says so.
    expect_model_warnings(LIT_SAMPLE_ID, maps::plane(), "TANGENT",
                          {"a primitive has no tangents: they were generated"});
}

TEST(NormalMapping, BadModelIsNamed) {
    const fs::path missing = artifact_dir(LIT_SAMPLE_ID) / "no-such-model.gltf";
    const RunResult r = run(LIT_SAMPLE_ID, {"--headless", "--model", missing.string(), "--output",
                                            (artifact_dir(LIT_SAMPLE_ID) / "x.png").string()});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("no-such-model.gltf"), std::string::npos) << r.err;
}

TEST(NormalMapping, BadHeightMapIsNamed) {
    const fs::path missing = artifact_dir(LIT_SAMPLE_ID) / "no-such-height.png";
    const RunResult r =
        run(LIT_SAMPLE_ID, {"--headless", "--height-map", missing.string(), "--output",
                            (artifact_dir(LIT_SAMPLE_ID) / "x.png").string()});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("no-such-height.png: no such file"), std::string::npos) << r.err;
}

TEST(NormalMapping, AColourMapMissingAfterTheUploadsEndsCleanly) {
    // A copy of the sample whose assets lack the colour map, read after setup has submitted the
    // normal map's upload and dispatch: the images they use are destroyed while the sample
    // unwinds, which must wait for them (no validation message) and report one line.
    const fs::path build = sample_path(LIT_SAMPLE_ID).parent_path().parent_path();
    const fs::path root = artifact_dir(LIT_SAMPLE_ID) / "no-colour-map";
    fs::remove_all(root);
    fs::create_directories(root / "bin");
    fs::copy_file(sample_path(LIT_SAMPLE_ID), root / "bin" / LIT_SAMPLE_ID);
    fs::create_directory_symlink(build / "shaders", root / "shaders");
    fs::create_directory_symlink(build / "lib", root / "lib");
    fs::copy(build / "assets", root / "assets", fs::copy_options::recursive);
    ASSERT_TRUE(fs::remove(root / "assets" / maps::kColorMap));
    const RunResult r =
        run_command((root / "bin" / LIT_SAMPLE_ID).string(),
                    {"--headless", "--validation", "--output", "x.png"}, {.cwd = root});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(maps::kColorMap + ": no such file"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

TEST(NormalMapping, Help) {
    expect_parameters(LIT_SAMPLE_ID,
                      {"light_position", "shininess", "normal_map", "flip_green", "ambient_term",
                       "diffuse_term", "specular_term"},
                      {"N", "G", "1", "2", "3", "Left", "PageUp"});
}
