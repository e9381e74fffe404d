// 21_gltf_model: the bundled model agrees with the oracle, which samples the model's maps on the
// CPU and applies them as glTF defines them (base colour x factor, normalTexture.scale on the
// decoded x and y, roughness in green, occlusion in red with its strength) to the lecture's
// equation; each map, and each switch, changes what it should. The .glb form of the model, with
// its maps embedded, renders the same frame, and a moved, hundredfold model is framed the same.
#include "cpu_texture.hpp"
#include "gltf.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <optional>

using namespace lit;
using namespace lit::test;
namespace fs = std::filesystem;

namespace {

const std::string kSize = "320x240";

fs::path asset(const std::string& name) {
    return fs::path(LIT_SOURCE_ASSET_DIR) / name;
}

// What the oracle knows of one material: its factors and its maps, each sampled as the sample
// uploads it (mip-mapped, linear, repeat; sRGB for the base colour only).
struct OracleMaterial {
    MaterialData factors;
    std::optional<oracle::CpuTexture> base_color, normal, metallic_roughness, occlusion;
};

struct Switches {
    bool normal = true, specular = true, occlusion = true;
};

std::vector<OracleMaterial> materials_of(const ModelData& data) {
    std::vector<OracleMaterial> out;
    for (const ModelPart& part : data.parts) {
        OracleMaterial m;
        if (part.material >= 0)
            m.factors = data.materials[size_t(part.material)];
        auto texture = [&](int index, bool srgb) -> std::optional<oracle::CpuTexture> {
            if (index < 0 || !data.images[size_t(index)])
                return std::nullopt;
            return oracle::CpuTexture(*data.images[size_t(index)], true, srgb);
        };
        m.base_color = texture(m.factors.base_color_texture, true);
        m.normal = texture(m.factors.normal_texture, false);
        m.metallic_roughness = texture(m.factors.metallic_roughness_texture, false);
        m.occlusion = texture(m.factors.occlusion_texture, false);
        out.push_back(std::move(m));
    }
    return out;
}

// The lecture's equation with a glTF material per object, from the glTF specification's
// definitions of the maps and the README's mapping of them onto the equation's materials.
oracle::Shader gltf_equation(const oracle::Light& light, const oracle::Material& material,
                             const oracle::Terms& terms, glm::vec3 eye,
                             std::shared_ptr<const std::vector<OracleMaterial>> materials,
                             Switches on) {
    return [=](const oracle::Surface& s) {
        const OracleMaterial& m = (*materials)[size_t(s.object)];
        auto sample = [&](const std::optional<oracle::CpuTexture>& t) {
            return t ? t->sample(s.uv, s.duv_dx, s.duv_dy) : glm::vec4(1.0f);
        };
        oracle::Surface lit_surface = s;
        if (m.normal && on.normal) {
            // n = (2 texel - 1) with x, y scaled, along T, B = cross(N, T) w, N.
            glm::vec3 n = glm::vec3(sample(m.normal)) * 2.0f - 1.0f;
            n.x *= m.factors.normal_scale;
            n.y *= m.factors.normal_scale;
            const glm::vec3 N = s.normal, t = glm::vec3(s.tangent);
            const glm::vec3 T = glm::normalize(t - glm::dot(t, N) * N);
            const glm::vec3 B = glm::cross(N, T) * s.tangent.w;
            lit_surface.normal = glm::normalize(n.x * T + n.y * B + n.z * N);
        }
        oracle::Material texel = material;
        texel.diffuse *= glm::vec3(sample(m.base_color)) * glm::vec3(m.factors.base_color);
        const float roughness =
            m.factors.roughness * (on.specular ? sample(m.metallic_roughness).g : 1.0f);
        texel.specular *= 1.0f - roughness;
        if (m.occlusion && on.occlusion)
            texel.ambient *= 1.0f + m.factors.occlusion_strength * (sample(m.occlusion).r - 1.0f);
        return oracle::lighting(light, texel, terms, lit_surface, eye);
    };
}

// The oracle's frame of `data` (the scene the sample builds from the same file), seen from the
// camera fitted to `lo`, `hi`: the test's own idea of the model's bounds.
oracle::Expected expect_model(const img::Image& frame, const ModelData& data, glm::vec3 lo,
                              glm::vec3 hi, const oracle::Terms& terms = {}, Switches on = {},
                              const std::vector<const MeshData*>& meshes = {}) {
    const model::Frame f = model::frame(lo, hi);
    const OrbitCamera camera = model::camera(f);
    std::vector<oracle::Object> objects;
    for (size_t i = 0; i < data.parts.size(); ++i)
        objects.push_back({meshes.empty() ? &data.parts[i].mesh : meshes[i]});
    const PointLight light = model::light(model::light_position(f, model::kLightOffset));
    return oracle::expect(
        camera, full_frame(frame), frame.width, frame.height, objects,
        gltf_equation(to_oracle(light), to_oracle(model::material()), terms, camera.eye(),
                      std::make_shared<const std::vector<OracleMaterial>>(materials_of(data)), on));
}

const ModelData& bundled() {
    static const ModelData data = load_gltf(asset(model::kModel));
    return data;
}

// The bundled model's box: the mesh the generator writes is the unit-radius rounded cube.
const glm::vec3 kLo{-1.0f}, kHi{1.0f};

// Interior object pixels where frame and the oracle's other frame differ by more than 4/255:
// how much a map shows.
size_t differing(const img::Image& frame, const oracle::Expected& other) {
    return img::diff(
               frame, other.image(glm::vec3(0.0f)), 4,
               [&](int x, int y) { return other.at(x, y).object >= 0 && other.at(x, y).interior; })
        .over_tolerance;
}

} // namespace

TEST(GltfModel, BundledModelAgreesWithTheOracle) {
    ASSERT_EQ(bundled().parts.size(), 1u);
    ASSERT_EQ(bundled().warnings.size(), 0u) << bundled().warnings.front();
    const img::Image frame = render(LIT_SAMPLE_ID, "default", {}, kSize);
    ASSERT_FALSE(frame.empty());
    oracle::expect_agreement(frame, expect_model(frame, bundled(), kLo, kHi), "default",
                             artifact_dir(LIT_SAMPLE_ID));
    // The normal map must show: lit with the geometric normal, the oracle differs widely.
    EXPECT_GT(differing(frame, expect_model(frame, bundled(), kLo, kHi, {}, {.normal = false})),
              2000u);
}

TEST(GltfModel, AmbientTermIsOcclusionTimesLightTimesMaterial) {
    const img::Image frame = render(
        LIT_SAMPLE_ID, "ambient", set("diffuse_term", false) + set("specular_term", false), kSize);
    ASSERT_FALSE(frame.empty());
    const oracle::Terms ambient{true, false, false};
    oracle::expect_agreement(frame, expect_model(frame, bundled(), kLo, kHi, ambient), "ambient",
                             artifact_dir(LIT_SAMPLE_ID), 1);
    EXPECT_GT(
        differing(frame, expect_model(frame, bundled(), kLo, kHi, ambient, {.occlusion = false})),
        1000u);
}

TEST(GltfModel, SpecularTermFollowsRoughness) {
    const img::Image frame = render(LIT_SAMPLE_ID, "specular",
                                    set("ambient_term", false) + set("diffuse_term", false), kSize);
    ASSERT_FALSE(frame.empty());
    const oracle::Terms specular{false, false, true};
    oracle::expect_agreement(frame, expect_model(frame, bundled(), kLo, kHi, specular), "specular",
                             artifact_dir(LIT_SAMPLE_ID));
    // Without the map the material is fully rough (roughnessFactor 1): no highlight at all.
    EXPECT_GT(
        differing(frame, expect_model(frame, bundled(), kLo, kHi, specular, {.specular = false})),
        300u);
}

TEST(GltfModel, MapsSwitchedOff) {
    const img::Image frame = render(
        LIT_SAMPLE_ID, "maps-off",
        set("normal_map", false) + set("specular_map", false) + set("occlusion_map", false), kSize);
    ASSERT_FALSE(frame.empty());
    oracle::expect_agreement(frame,
                             expect_model(frame, bundled(), kLo, kHi, {},
                                          {.normal = false, .specular = false, .occlusion = false}),
                             "maps-off", artifact_dir(LIT_SAMPLE_ID));
}

// The .glb form: the same mesh and material, the map files' bytes inside the file.
TEST(GltfModel, GlbWithEmbeddedMapsRendersTheSameFrame) {
    const fs::path glb = artifact_dir(LIT_SAMPLE_ID) / "tiled_box.glb";
    MaterialFiles files;
    files.factors = bundled().materials.at(0);
    const fs::path dir = asset("models");
    files.base_color = dir / "tiled_box_color.png";
    files.normal = dir / "tiled_box_normal.png";
    files.metallic_roughness = dir / "tiled_box_metallic_roughness.png";
    files.occlusion = dir / "tiled_box_occlusion.png";
    save_gltf(glb, bundled().parts[0].mesh, "tiled_box", &files);
    const ModelData reloaded = load_gltf(glb);
    ASSERT_EQ(reloaded.images.size(), 4u);
    for (const auto& image : reloaded.images)
        ASSERT_TRUE(image.has_value()) << "an embedded map did not load";

    const img::Image gltf = render(LIT_SAMPLE_ID, "default", {}, kSize);
    const img::Image frame = render(LIT_SAMPLE_ID, "glb", {"--model", glb.string()}, kSize);
    ASSERT_FALSE(frame.empty());
    const img::DiffReport d = img::diff(frame, gltf, 0);
    EXPECT_EQ(d.over_tolerance, 0u) << d.describe();
}

// Framing: the camera and the light follow the bounds, so the same model a hundred times larger
// and elsewhere shows the same picture (the equation depends on directions only, and
// attenuation is off), and the oracle, cast with the test's own bounds, agrees.
TEST(GltfModel, MovedAndScaledModelIsFramedTheSame) {
    const glm::vec3 offset{50.0f, -20.0f, 7.0f};
    const float scale = 100.0f;
    MeshData mesh = bundled().parts[0].mesh;
    for (Vertex& v : mesh.vertices)
        v.position = v.position * scale + offset;
    const fs::path dir = artifact_dir(LIT_SAMPLE_ID) / "scaled";
    fs::create_directories(dir);
    for (const char* map : {"tiled_box_color.png", "tiled_box_normal.png",
                            "tiled_box_metallic_roughness.png", "tiled_box_occlusion.png"})
        fs::copy_file(asset("models") / map, dir / map, fs::copy_options::overwrite_existing);
    MaterialFiles files;
    files.factors = bundled().materials.at(0);
    files.base_color = dir / "tiled_box_color.png";
    files.normal = dir / "tiled_box_normal.png";
    files.metallic_roughness = dir / "tiled_box_metallic_roughness.png";
    files.occlusion = dir / "tiled_box_occlusion.png";
    const fs::path path = dir / "big.gltf";
    save_gltf(path, mesh, "big", &files);
    ASSERT_TRUE(fs::exists(dir / "big.bin"));

    const img::Image frame = render(LIT_SAMPLE_ID, "scaled", {"--model", path.string()}, kSize);
    ASSERT_FALSE(frame.empty());
    const ModelData data = load_gltf(path);
    oracle::expect_agreement(frame,
                             expect_model(frame, data, kLo * scale + offset, kHi * scale + offset),
                             "scaled", artifact_dir(LIT_SAMPLE_ID));
    const img::Image original = render(LIT_SAMPLE_ID, "default", {}, kSize);
    const img::DiffReport d = img::diff(frame, original, 2);
    EXPECT_LT(d.over_tolerance, size_t(frame.width * frame.height) / 200) << d.describe();
}

TEST(GltfModel, Help) {
    expect_parameters(LIT_SAMPLE_ID,
                      {"light_position", "shininess", "normal_map", "specular_map", "occlusion_map",
                       "ambient_term"},
                      {"N", "S", "O", "1", "2", "3"});
}
