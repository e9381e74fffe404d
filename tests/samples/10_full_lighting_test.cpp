// 10_full_lighting: sphere and floor are the lecture's whole equation, as the oracle evaluates
// it, with the terms and the attenuation factor switched as the sample was told.
#include "gltf.hpp"
#include "harness.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;

namespace {

void check(const std::string& tag, const std::vector<std::string>& args, const PointLight& l,
           const Material& m, const Terms& terms = {}) {
    const img::Image frame = render(LIT_SAMPLE_ID, tag, args);
    ASSERT_FALSE(frame.empty());
    const MeshData sphere = together::sphere(), floor = together::floor();
    const OrbitCamera camera = together::camera();
    const oracle::Expected expected = oracle::expect(
        camera, full_frame(frame), frame.width, frame.height,
        {{&sphere}, {&floor, together::floor_model()}},
        oracle::equation(to_oracle(l, terms), to_oracle(m), to_oracle(terms), camera.eye()));
    oracle::expect_agreement(frame, expected, tag, artifact_dir(LIT_SAMPLE_ID));
}

} // namespace

TEST(FullLighting, DefaultFrameAndHelp) {
    check("default", {}, together::light(), together::material());
    // --help lists the lecture quantities the sample takes and its window keys.
    expect_parameters(LIT_SAMPLE_ID,
                      {"spin", "light_position", "light_ambient", "light_diffuse", "light_specular",
                       "material_ambient", "material_diffuse", "material_specular", "shininess",
                       "kc", "kl", "kq", "ambient_term", "diffuse_term", "specular_term",
                       "attenuation"},
                      {"1", "2", "3", "A", "Left", "Right", "Up", "Down", "PageUp", "PageDown"});
}

TEST(FullLighting, AnotherLightAndMaterial) {
    PointLight light = together::light();
    Material material = together::material();
    light.position = {-1.5f, 2.5f, 2.0f};
    light.kl = 0.3f;
    light.kq = 0.02f;
    light.specular = {0.9f, 0.9f, 1.0f};
    light.ambient = {0.35f, 0.2f, 0.05f}; // coloured: each channel must meet its own
    material.diffuse = {0.3f, 0.5f, 0.8f};
    material.specular = {1.0f, 1.0f, 1.0f};
    material.shininess = 8.0f;
    check("other",
          set("light_position", light.position) + set("kl", light.kl) + set("kq", light.kq) +
              set("light_ambient", light.ambient) + set("light_specular", light.specular) +
              set("material_diffuse", material.diffuse) +
              set("material_specular", material.specular) + set("shininess", material.shininess),
          light, material);
}

// A highlight so broad that it reaches the terminator: past it, where the surface faces away
// from the light, there is no specular term however near the mirror direction the eye is.
TEST(FullLighting, ABroadHighlightStopsAtTheTerminator) {
    Material material = together::material();
    material.specular = {1.0f, 1.0f, 1.0f};
    material.shininess = 2.0f;
    check("broad-highlight",
          set("material_specular", material.specular) + set("shininess", material.shininess),
          together::light(), material);
}

TEST(FullLighting, TermsSwitchedOff) {
    Terms terms;
    terms.ambient = false;
    terms.attenuation = false;
    check("no-ambient-unattenuated", set("ambient_term", false) + set("attenuation", false),
          together::light(), together::material(), terms);
    Terms no_diffuse;
    no_diffuse.diffuse = false;
    check("no-diffuse", set("diffuse_term", false), together::light(), together::material(),
          no_diffuse);
    Terms no_specular;
    no_specular.specular = false;
    check("no-specular", set("specular_term", false), together::light(), together::material(),
          no_specular);
}

// light_directional: L is the direction light_position alone, the same at every point, and
// nothing is attenuated, however strong kl and kq are.
TEST(FullLighting, DirectionalLight) {
    PointLight light = together::light();
    light.directional = true;
    light.position = {-1.0f, 2.0f, 0.5f};
    light.kl = 2.0f;
    check("directional",
          set("light_directional", true) + set("light_position", light.position) +
              set("kl", light.kl),
          light, together::material());
}

// --model lights any glTF model, fitted into the unit sphere, alone: no floor.
TEST(FullLighting, ModelFromGltf) {
    const std::filesystem::path path =
        std::filesystem::path(LIT_SOURCE_ASSET_DIR) / "meshes" / "torus.glb";
    const img::Image frame = render(LIT_SAMPLE_ID, "model", {"--model", path.string()});
    ASSERT_FALSE(frame.empty());
    const MeshData model = fitted_mesh(load_gltf(path, false));
    const OrbitCamera camera = unit_sphere_view(together::camera());
    const PointLight l = together::light();
    const oracle::Expected expected =
        oracle::expect(camera, full_frame(frame), frame.width, frame.height, {{&model}},
                       oracle::equation(to_oracle(l), to_oracle(together::material()),
                                        to_oracle(Terms{}), camera.eye()));
    oracle::expect_agreement(frame, expected, "model", artifact_dir(LIT_SAMPLE_ID));
}

// spin turns a --model model about its vertical axis while the light and the camera stay: the
// vertex shader must turn positions and normals with it. The oracle turns the fitted cube itself,
// by the angle worked out here.
TEST(FullLighting, ATurnedModelIsLitAsItNowFaces) {
    const std::filesystem::path path =
        std::filesystem::path(LIT_SOURCE_ASSET_DIR) / "meshes" / "cube.glb";
    const float spin = 0.8f, time = 0.75f;
    const img::Image frame =
        render(LIT_SAMPLE_ID, "turned",
               std::vector<std::string>{"--model", path.string(), "--time", text(time)} +
                   set("spin", spin));
    ASSERT_FALSE(frame.empty());
    const MeshData model = fitted_mesh(load_gltf(path, false));
    const OrbitCamera camera = unit_sphere_view(together::camera());
    const glm::mat4 turned = glm::rotate(glm::mat4(1.0f), spin * time, glm::vec3(0, 1, 0));
    const oracle::Expected expected = oracle::expect(
        camera, full_frame(frame), frame.width, frame.height, {{&model, turned}},
        oracle::equation(to_oracle(together::light()), to_oracle(together::material()),
                         to_oracle(Terms{}), camera.eye()));
    oracle::expect_agreement(frame, expected, "turned", artifact_dir(LIT_SAMPLE_ID));

    expect_spin_ignored_without_model(LIT_SAMPLE_ID);
}

// What the loader made up for a --model file is said, as every sample taking --model says it.
TEST(FullLighting, WhatTheLoaderMadeUpIsSaid) {
    expect_model_warnings(LIT_SAMPLE_ID, make_cube(), "NORMAL",
                          {"a primitive has no normals: flat normals were computed"});
}

TEST(FullLighting, MissingModelIsNamed) {
    const RunResult r = run(LIT_SAMPLE_ID, {"--headless", "--model", "no-such-model.glb"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("no-such-model.glb"), std::string::npos) << r.err;
    // An empty name is a bad command line, not a quiet run of the sphere and floor.
    const RunResult empty = run(LIT_SAMPLE_ID, {"--headless", "--model", ""});
    EXPECT_EQ(empty.exit_code, 2) << empty.err;
    EXPECT_NE(empty.err.find("--model needs a PATH"), std::string::npos) << empty.err;
}
