// 13_more_polygons: each tessellation is the equation lit per vertex of that mesh (Gouraud, as
// the oracle interpolates it); against the true sphere lit per pixel, the error, max and mean
// over the object's pixels, falls as the tessellation rises; and the highlight's peak moves
// onto the analytic point where N = H.
#include "gltf.hpp"
#include "harness.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <optional>

using namespace lit;
using namespace lit::test;

namespace {

oracle::Shader shader(const oracle::Terms& terms = {}) {
    return oracle::equation(to_oracle(lighting::light()), to_oracle(lighting::material()), terms,
                            lighting::camera().eye());
}

// Each panel of the default tessellations is its mesh lit per vertex.
void expect_panels(const std::string& tag, const std::vector<std::string>& args,
                   const oracle::Terms& terms = {}) {
    const size_t n = more_polygons::kPanels.size();
    const img::Image frame = render(LIT_SAMPLE_ID, tag, args, std::to_string(80 * n) + "x80");
    ASSERT_FALSE(frame.empty());
    for (size_t i = 0; i < n; ++i) {
        const MeshData sphere = more_polygons::sphere(more_polygons::kPanels[i]);
        const oracle::Expected e = oracle::expect(
            lighting::camera(), column(frame, uint32_t(i), uint32_t(n)), frame.width, frame.height,
            {{&sphere, glm::mat4(1), oracle::Shading::PerVertex}}, shader(terms));
        oracle::expect_agreement(frame, e,
                                 tag + "-panel-" + std::to_string(more_polygons::kPanels[i]),
                                 artifact_dir(LIT_SAMPLE_ID), 2, 0.995, 300);
    }
}

} // namespace

TEST(MorePolygons, DefaultPanelsAreGouraudOfTheirMeshesAndHelp) {
    expect_panels("default", {});
    expect_parameters(LIT_SAMPLE_ID,
                      {"segments", "spin", "light_position", "shininess", "specular_term"},
                      {"3", "Left", "Right", "Up", "Down", "PageUp", "PageDown"});
}

TEST(MorePolygons, SpecularTermSwitchedOff) {
    expect_panels("no-specular", set("specular_term", false), {.specular = false});
}

TEST(MorePolygons, ErrorFallsAndHighlightConvergesAsTessellationRises) {
    const OrbitCamera camera = lighting::camera();
    // The reference: a sphere so finely tessellated that, lit per pixel, it is the true sphere
    // to well under 1/255.
    const MeshData truth = lit::make_sphere(1.0f, 512, 256);
    const glm::vec3 peak =
        oracle::highlight_point({0, 0, 0}, 1.0f, lighting::light().position, camera.eye());
    std::vector<double> max_error, mean_error, peak_error;
    std::optional<oracle::Expected> exact_frame; // every frame is the same size
    const std::vector<int> levels{8, 16, 32, 64, 128, 256};
    for (int segments : levels) {
        const std::string tag = "segments-" + std::to_string(segments);
        const img::Image frame =
            render(LIT_SAMPLE_ID, tag, {"--set", "segments=" + std::to_string(segments)});
        ASSERT_FALSE(frame.empty());
        const MeshData mesh = more_polygons::sphere(segments);
        const oracle::Expected gouraud =
            oracle::expect(camera, full_frame(frame), frame.width, frame.height,
                           {{&mesh, glm::mat4(1), oracle::Shading::PerVertex}}, shader());
        oracle::expect_agreement(frame, gouraud, tag, artifact_dir(LIT_SAMPLE_ID));
        if (!exact_frame)
            exact_frame = oracle::expect(camera, full_frame(frame), frame.width, frame.height,
                                         {{&truth}}, shader());
        const oracle::Expected& exact = *exact_frame;

        // The object's pixels: inside both the mesh's outline and the true sphere's.
        int worst = 0;
        double sum = 0;
        size_t count = 0;
        for (int y = 0; y < frame.height; ++y)
            for (int x = 0; x < frame.width; ++x) {
                if (!gouraud.at(x, y).interior || gouraud.at(x, y).object < 0 ||
                    !exact.at(x, y).interior || exact.at(x, y).object < 0)
                    continue;
                const img::Rgba got = frame.at(x, y), want = to_rgba8(exact.at(x, y).color);
                const int e = std::max(
                    {std::abs(got.r - want.r), std::abs(got.g - want.g), std::abs(got.b - want.b)});
                worst = std::max(worst, e);
                sum += e;
                ++count;
            }
        ASSERT_GT(count, 3000u) << tag;
        max_error.push_back(worst);
        mean_error.push_back(sum / double(count));
        const img::Brightest top = img::brightest(frame);
        peak_error.push_back(glm::length(glm::vec2(top.x, top.y) -
                                         oracle::project(camera, full_frame(frame), peak)));
        std::printf("%s: error vs the true sphere max %d/255, mean %.3f/255 over %zu pixels; "
                    "highlight %.2f px from N = H\n",
                    tag.c_str(), worst, mean_error.back(), count, peak_error.back());
    }
    for (size_t i = 1; i < levels.size(); ++i) {
        const std::string step =
            std::to_string(levels[i - 1]) + " -> " + std::to_string(levels[i]) + " segments";
        EXPECT_LT(mean_error[i], mean_error[i - 1]) << "mean error, " << step;
        // Once the error is down to the 8-bit rounding of both sides, it can only stay there.
        if (max_error[i - 1] > 3)
            EXPECT_LT(max_error[i], max_error[i - 1]) << "max error, " << step;
        else
            EXPECT_LE(max_error[i], 3) << "max error, " << step;
    }
    EXPECT_LE(max_error.back(), 3) << "the finest sphere is the true sphere within rounding";
    EXPECT_LT(peak_error.back(), 1.5) << "the finest sphere's highlight peaks where N = H";
    EXPECT_GT(peak_error.front(), 2 * peak_error.back() + 1)
        << "the coarsest sphere's highlight is off";
}

TEST(MorePolygons, SegmentsRoundDownToATessellation) {
    // 100 is not one of the meshes: the sample draws 64 x 32.
    const img::Image frame = render(LIT_SAMPLE_ID, "segments-100", {"--set", "segments=100"});
    ASSERT_FALSE(frame.empty());
    const MeshData mesh = more_polygons::sphere(64);
    const OrbitCamera camera = lighting::camera();
    oracle::expect_agreement(frame,
                             oracle::expect(camera, full_frame(frame), frame.width, frame.height,
                                            {{&mesh, glm::mat4(1), oracle::Shading::PerVertex}},
                                            shader()),
                             "segments-100", artifact_dir(LIT_SAMPLE_ID));
}

// --model: any glTF model, lit per vertex alone; here with the light at infinity.
TEST(MorePolygons, ModelFromGltfUnderADirectionalLight) {
    const std::filesystem::path path =
        std::filesystem::path(LIT_SOURCE_ASSET_DIR) / "meshes" / "torus.glb";
    PointLight light = lighting::light();
    light.directional = true;
    light.position = {1.0f, 2.0f, 1.5f};
    const img::Image frame =
        render(LIT_SAMPLE_ID, "model",
               std::vector<std::string>{"--model", path.string()} + set("light_directional", true) +
                   set("light_position", light.position),
               "240x180");
    ASSERT_FALSE(frame.empty());
    const MeshData model = fitted_mesh(load_gltf(path, false));
    const OrbitCamera camera = unit_sphere_view(lighting::camera());
    const oracle::Expected e = oracle::expect(
        camera, full_frame(frame), frame.width, frame.height,
        {{&model, glm::mat4(1), oracle::Shading::PerVertex}},
        oracle::equation(to_oracle(light), to_oracle(lighting::material()), {}, camera.eye()));
    oracle::expect_agreement(frame, e, "model", artifact_dir(LIT_SAMPLE_ID));
}

// spin turns a --model model about its vertical axis while the light and the camera stay: the
// vertex shader, which lights per vertex, must turn positions and normals with it (the oracle
// turns the fitted cube itself). Without --model there is nothing it turns, and that is said.
TEST(MorePolygons, ATurnedModelIsLitAsItNowFaces) {
    const std::filesystem::path path =
        std::filesystem::path(LIT_SOURCE_ASSET_DIR) / "meshes" / "cube.glb";
    const float spin = -0.7f, time = 1.0f;
    const img::Image frame =
        render(LIT_SAMPLE_ID, "turned",
               std::vector<std::string>{"--model", path.string(), "--time", text(time)} +
                   set("spin", spin),
               "240x180");
    ASSERT_FALSE(frame.empty());
    const MeshData model = fitted_mesh(load_gltf(path, false));
    const OrbitCamera camera = unit_sphere_view(lighting::camera());
    const glm::mat4 turned = glm::rotate(glm::mat4(1.0f), spin * time, glm::vec3(0, 1, 0));
    const oracle::Expected e =
        oracle::expect(camera, full_frame(frame), frame.width, frame.height,
                       {{&model, turned, oracle::Shading::PerVertex}},
                       oracle::equation(to_oracle(lighting::light()),
                                        to_oracle(lighting::material()), {}, camera.eye()));
    oracle::expect_agreement(frame, e, "turned", artifact_dir(LIT_SAMPLE_ID));

    expect_spin_ignored_without_model(LIT_SAMPLE_ID);
}

// What the loader made up for a --model file is said, as every sample taking --model says it;
// and so is the segments the model makes of no use, which drew nothing different, also when a
// later --batch request sets it.
TEST(MorePolygons, WhatTheLoaderMadeUpAndTheIgnoredSegmentsAreSaid) {
    const std::string ignored = " is ignored: --model draws the model in place of the spheres";
    expect_model_warnings(
        LIT_SAMPLE_ID, make_cube(), "NORMAL",
        {"a primitive has no normals: flat normals were computed", "--set segments=8" + ignored},
        {"--set", "segments=8"});

    const std::filesystem::path dir = artifact_dir(LIT_SAMPLE_ID);
    const std::filesystem::path requests = dir / "segments-requests.txt";
    std::ofstream(requests) << "--output\n"
                            << (dir / "a.ppm").string() << "\n\n"
                            << "--output\n"
                            << (dir / "b.ppm").string() << "\n--set\nsegments=16\n\n";
    const RunResult r = run(LIT_SAMPLE_ID,
                            {"--batch", "--validation", "--size", "32x24", "--model",
                             (dir / "no-NORMAL.gltf").string()},
                            {.input = requests});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const std::string warning = LIT_SAMPLE_ID ": warning: --set segments=16" + ignored + "\n";
    EXPECT_NE(r.err.find(warning), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(warning), r.err.rfind(warning)) << "said once, for its request: " << r.err;
    EXPECT_NE(r.out.find("done " + (dir / "b.ppm").string()), std::string::npos) << r.out;

    // What only a sample that maps a model would miss is not said: 13 draws its shape alone.
    const std::filesystem::path no_uvs = dir / "no-uvs.gltf";
    save_gltf_without(no_uvs, make_sphere(1.0f, 16, 8), "TEXCOORD_0");
    const RunResult plain =
        run(LIT_SAMPLE_ID, {"--headless", "--size", "32x24", "--model", no_uvs.string(), "--output",
                            (dir / "c.ppm").string()});
    EXPECT_EQ(plain.exit_code, 0) << plain.err;
    EXPECT_EQ(plain.err, "") << "no texture coordinates or tangents: nothing 13 draws";
}
