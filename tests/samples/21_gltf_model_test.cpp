// 21_gltf_model: the bundled model agrees with the oracle, which samples the model's maps on the
// CPU and reads them as glTF defines them (base colour x factor, normalTexture.scale on the
// decoded x and y, roughness in green, occlusion in red with its strength), applied to the
// lecture's equation as the sample's README maps them; each map, and each switch, changes what it
// should. The .glb form of the model, with its maps embedded, renders the same frame, and a moved,
// hundredfold model is framed the same. Broken models, written here at test time, either render
// with the documented fallback (which the oracle reproduces) or end with a one-line error naming
// the file.
#include "cpu_texture.hpp"
#include "gltf.hpp"
#include "image_io.hpp"
#include "lighting_case.hpp"
#include "scene.hpp"

#include <algorithm>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <optional>
#include <sstream>
#include <sys/stat.h>

using namespace lit;
using namespace lit::test;
namespace fs = std::filesystem;

namespace {

const std::string kSize = "320x240";

fs::path asset(const std::string& name) {
    return fs::path(LIT_SOURCE_ASSET_DIR) / name;
}

// What the oracle knows of one material: its factors and its maps, each sampled as the sample
// uploads it (mip-mapped, linear, repeat, used as stored).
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
        auto texture = [&](int index) -> std::optional<oracle::CpuTexture> {
            if (index < 0 || !data.images[size_t(index)])
                return std::nullopt;
            return oracle::CpuTexture(*data.images[size_t(index)], true, false);
        };
        m.base_color = texture(m.factors.base_color_texture);
        m.normal = texture(m.factors.normal_texture);
        m.metallic_roughness = texture(m.factors.metallic_roughness_texture);
        m.occlusion = texture(m.factors.occlusion_texture);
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
        // The base colour is the surface's colour: ambient and diffuse.
        const glm::vec3 base = glm::vec3(sample(m.base_color)) * glm::vec3(m.factors.base_color);
        texel.ambient *= base;
        texel.diffuse *= base;
        const float roughness =
            m.factors.roughness * (on.specular ? sample(m.metallic_roughness).g : 1.0f);
        texel.specular *= 1.0f - roughness;
        if (m.occlusion && on.occlusion)
            texel.ambient *= 1.0f + m.factors.occlusion_strength * (sample(m.occlusion).r - 1.0f);
        return oracle::lighting(light, texel, terms, lit_surface, eye);
    };
}

// The oracle's frame of `data` (the scene the sample builds from the same file), seen from the
// camera fitted to `lo`, `hi`: the test's own idea of the model's bounds; placed by `placed`.
oracle::Expected expect_model(const img::Image& frame, const ModelData& data, glm::vec3 lo,
                              glm::vec3 hi, const oracle::Terms& terms = {}, Switches on = {},
                              const std::vector<const MeshData*>& meshes = {},
                              const glm::mat4& placed = glm::mat4(1.0f)) {
    const model::Frame f = model::frame(lo, hi);
    const OrbitCamera camera = model::camera(f);
    std::vector<oracle::Object> objects;
    for (size_t i = 0; i < data.parts.size(); ++i)
        objects.push_back({meshes.empty() ? &data.parts[i].mesh : meshes[i], placed});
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

// The model turned `angle` radians about the vertical axis through `centre`, worked out here
// rather than with the sample's lit::turned.
glm::mat4 turned_about(glm::vec3 centre, float angle) {
    return glm::translate(glm::mat4(1.0f), centre) *
           glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0, 1, 0)) *
           glm::translate(glm::mat4(1.0f), -centre);
}

// The share of the fully lit model's pixels that must agree within 2/255. The base colour scales
// the ambient and the diffuse term, so along the grout's texel-sharp edges, where lavapipe's
// filtering and the oracle's differ a little, the two differences add up: about 0.6% of the
// pixels are 3-8/255 out (0.4% when only the diffuse term had the colour).
constexpr double kLitFraction = 0.99;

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
                             artifact_dir(LIT_SAMPLE_ID), 2, kLitFraction);
    // The normal map must show: lit with the geometric normal, the oracle differs widely.
    EXPECT_GT(differing(frame, expect_model(frame, bundled(), kLo, kHi, {}, {.normal = false})),
              2000u);
}

// spin turns the model about the vertical axis through its centre while the light and the
// camera stay: positions, normals and the normal map's tangents must all turn with it (the
// oracle turns the mesh itself by the angle worked out here), or the light falls on the model as
// if it had not turned.
TEST(GltfModel, ATurnedModelIsLitAsItNowFaces) {
    const float spin = 0.9f, time = 1.5f;
    const img::Image frame =
        render(LIT_SAMPLE_ID, "turned",
               set("spin", spin) + std::vector<std::string>{"--time", text(time)}, kSize);
    ASSERT_FALSE(frame.empty());
    const glm::mat4 turned = turned_about((kLo + kHi) * 0.5f, spin * time);
    oracle::expect_agreement(frame, expect_model(frame, bundled(), kLo, kHi, {}, {}, {}, turned),
                             "turned", artifact_dir(LIT_SAMPLE_ID), 2, kLitFraction);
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
// and elsewhere, or a millionth of its size (micrometres), shows the same picture (the equation
// depends on directions only, and attenuation is off). For the larger one the oracle, cast with
// the test's own bounds, agrees too (its ray caster's epsilons are not for micrometres).
TEST(GltfModel, MovedAndScaledModelIsFramedTheSame) {
    const img::Image original = render(LIT_SAMPLE_ID, "default", {}, kSize);
    for (const auto& [name, scale, offset] :
         {std::tuple{"big", 100.0f, glm::vec3{50.0f, -20.0f, 7.0f}},
          std::tuple{"tiny", 1e-6f, glm::vec3{5e-7f, -2e-7f, 7e-8f}}}) {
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
        const fs::path path = dir / (std::string(name) + ".gltf");
        save_gltf(path, mesh, name, &files);
        ASSERT_TRUE(fs::exists(dir / (std::string(name) + ".bin")));

        const img::Image frame = render(LIT_SAMPLE_ID, name, {"--model", path.string()}, kSize);
        ASSERT_FALSE(frame.empty());
        if (scale > 1.0f) {
            const glm::vec3 lo = kLo * scale + offset, hi = kHi * scale + offset;
            oracle::expect_agreement(frame, expect_model(frame, load_gltf(path), lo, hi), name,
                                     artifact_dir(LIT_SAMPLE_ID), 2, kLitFraction);
            // spin turns the copy about its own centre, where the camera looks, not the origin.
            const float spin = 0.6f, time = 2.0f;
            const std::string tag = std::string(name) + "-turned";
            const img::Image turned =
                render(LIT_SAMPLE_ID, tag,
                       std::vector<std::string>{"--model", path.string(), "--time", text(time)} +
                           set("spin", spin),
                       kSize);
            ASSERT_FALSE(turned.empty());
            const glm::mat4 about_centre = turned_about(offset, spin * time);
            oracle::expect_agreement(
                turned, expect_model(turned, load_gltf(path), lo, hi, {}, {}, {}, about_centre),
                tag, artifact_dir(LIT_SAMPLE_ID), 2, kLitFraction);
        }
        const img::DiffReport d = img::diff(frame, original, 2);
        EXPECT_LT(d.over_tolerance, size_t(frame.width * frame.height) / 200)
            << name << ": " << d.describe();
    }
}

// Factors other than 1, as models carry them, and occlusion packed with roughness and metallic
// in one texture (R, G, B: the common "ORM" map): the oracle reads each as glTF defines it, so
// a shader that ignored a factor, or read occlusion from another channel, would disagree.
TEST(GltfModel, FactorsAndAPackedOcclusionMapAgreeWithTheOracle) {
    const fs::path dir = artifact_dir(LIT_SAMPLE_ID) / "factors";
    fs::create_directories(dir);
    const fs::path maps = asset("models");
    for (const char* map : {"tiled_box_color.png", "tiled_box_normal.png"})
        fs::copy_file(maps / map, dir / map, fs::copy_options::overwrite_existing);
    // R from the occlusion map, G and B from the metallic-roughness map: the channels differ.
    const ImageData occlusion = read_image(maps / "tiled_box_occlusion.png");
    ImageData orm = read_image(maps / "tiled_box_metallic_roughness.png");
    ASSERT_EQ(orm.width, occlusion.width);
    ASSERT_EQ(orm.height, occlusion.height);
    size_t channels_differ = 0;
    for (size_t i = 0; i < orm.rgba.size(); i += 4) {
        orm.rgba[i] = occlusion.rgba[i];
        channels_differ += std::abs(int(orm.rgba[i]) - int(orm.rgba[i + 1])) > 16;
    }
    ASSERT_GT(channels_differ, orm.rgba.size() / 4 / 10) << "occlusion and roughness too alike";
    write_image(dir / "orm.png", orm.width, orm.height, orm.rgba);

    MaterialFiles files;
    files.factors = bundled().materials.at(0);
    files.factors.base_color = {0.9f, 0.55f, 0.35f, 1.0f};
    files.factors.normal_scale = 0.35f;
    files.factors.occlusion_strength = 0.5f;
    files.base_color = dir / "tiled_box_color.png";
    files.normal = dir / "tiled_box_normal.png";
    files.metallic_roughness = dir / "orm.png";
    files.occlusion = dir / "orm.png";
    const fs::path path = dir / "factors.gltf";
    save_gltf(path, bundled().parts[0].mesh, "factors", &files);
    const ModelData loaded = load_gltf(path);
    ASSERT_EQ(loaded.materials.size(), 1u);
    // The oracle's factors are the ones written, not the loader's reading of them (a factor it
    // misread would be on both sides); its maps are the loaded images, checked by loaders_test.
    ModelData data = loaded;
    MaterialData& written = data.materials[0];
    written = files.factors;
    written.base_color_texture = loaded.materials[0].base_color_texture;
    written.metallic_roughness_texture = loaded.materials[0].metallic_roughness_texture;
    written.normal_texture = loaded.materials[0].normal_texture;
    written.occlusion_texture = loaded.materials[0].occlusion_texture;
    ModelData plain = data; // the same maps with every factor 1
    plain.materials[0].base_color = glm::vec4(1.0f);
    plain.materials[0].normal_scale = plain.materials[0].occlusion_strength = 1.0f;

    const img::Image frame = render(LIT_SAMPLE_ID, "factors", {"--model", path.string()}, kSize);
    ASSERT_FALSE(frame.empty());
    oracle::expect_agreement(frame, expect_model(frame, data, kLo, kHi), "factors",
                             artifact_dir(LIT_SAMPLE_ID), 2, kLitFraction);
    EXPECT_GT(differing(frame, expect_model(frame, plain, kLo, kHi)), 5000u)
        << "the factors should show";
    // The ambient term alone, where occlusion and its strength show.
    const img::Image ambient = render(LIT_SAMPLE_ID, "factors-ambient",
                                      std::vector<std::string>{"--model", path.string()} +
                                          set("diffuse_term", false) + set("specular_term", false),
                                      kSize);
    ASSERT_FALSE(ambient.empty());
    const oracle::Terms ambient_only{true, false, false};
    oracle::expect_agreement(ambient, expect_model(ambient, data, kLo, kHi, ambient_only),
                             "factors-ambient", artifact_dir(LIT_SAMPLE_ID), 1);
    ModelData full_strength = data;
    full_strength.materials[0].occlusion_strength = 1.0f;
    EXPECT_GT(differing(ambient, expect_model(ambient, full_strength, kLo, kHi, ambient_only)),
              1000u)
        << "the occlusion strength should show";
}

// ---------------------------------------------------------------------------------------------
// Broken models: a square written by hand here, so each lacks exactly what the case says.

// The square facing +z, side 2, v down the image, wound counter-clockwise from the front.
MeshData square() {
    MeshData m;
    const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (glm::vec2 c : corners) {
        Vertex v;
        v.position = {c.x, c.y, 0.0f};
        v.normal = {0, 0, 1};
        v.uv = {(c.x + 1) / 2, (1 - c.y) / 2};
        v.tangent = {1, 0, 0, 1};
        m.vertices.push_back(v);
    }
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

struct SquareFile {
    bool normals = true, uvs = true;
    std::string texture = "color.png"; // the base colour map's uri, beside the file
};

// Writes <dir>/<name>.gltf and <name>.bin: the square, with a material whose base colour map is
// `texture` and whose roughness is 0.4.
fs::path write_square(const std::string& name, const SquareFile& file) {
    const fs::path dir = artifact_dir(LIT_SAMPLE_ID) / "broken";
    fs::create_directories(dir);
    fs::copy_file(asset("models/tiled_box_color.png"), dir / "color.png",
                  fs::copy_options::overwrite_existing);
    const MeshData m = square();
    std::vector<float> data;
    for (const Vertex& v : m.vertices)
        data.insert(data.end(), {v.position.x, v.position.y, v.position.z});
    for (const Vertex& v : m.vertices)
        data.insert(data.end(), {v.normal.x, v.normal.y, v.normal.z});
    for (const Vertex& v : m.vertices)
        data.insert(data.end(), {v.uv.x, v.uv.y});
    std::vector<uint16_t> indices(m.indices.begin(), m.indices.end());
    {
        std::ofstream bin(dir / (name + ".bin"), std::ios::binary);
        bin.write(reinterpret_cast<const char*>(data.data()), std::streamsize(data.size() * 4));
        bin.write(reinterpret_cast<const char*>(indices.data()), 12);
    }
    std::string attributes = R"("POSITION": 0)";
    if (file.normals)
        attributes += R"(, "NORMAL": 1)";
    if (file.uvs)
        attributes += R"(, "TEXCOORD_0": 2)";
    std::ofstream(dir / (name + ".gltf")) << R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {)"
                                          << attributes << R"(}, "indices": 3, "material": 0}]}],
  "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                 "metallicFactor": 0.0, "roughnessFactor": 0.4}}],
  "textures": [{"source": 0}],
  "images": [{"uri": ")" << file.texture << R"("}],
  "buffers": [{"uri": ")" << name << R"(.bin", "byteLength": 140}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 96, "byteLength": 32},
                  {"buffer": 0, "byteOffset": 128, "byteLength": 12}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                 "min": [-1, -1, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
                {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
                {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}]
}
)";
    return dir / (name + ".gltf");
}

// The sample's stderr lines that are its warnings.
std::vector<std::string> warnings(const std::string& err) {
    std::vector<std::string> out;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);)
        if (line.starts_with(LIT_SAMPLE_ID ": warning: "))
            out.push_back(line);
    return out;
}

bool has_warning(const std::vector<std::string>& lines, const std::string& text) {
    return std::any_of(lines.begin(), lines.end(),
                       [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

// Renders the broken model (any validation message or crash fails), checks the warning it must
// print, and compares the frame with the oracle's square lit with the maps that remain.
void expect_fallback(const std::string& name, const SquareFile& file, const std::string& warning,
                     bool base_color_map) {
    const fs::path path = write_square(name, file);
    const fs::path output = artifact_dir(LIT_SAMPLE_ID) / (name + ".ppm");
    // Exit 0 also means no validation message (that would be exit 3).
    const RunResult r = run(LIT_SAMPLE_ID, {"--headless", "--validation", "--size", kSize,
                                            "--output", output.string(), "--model", path.string()});
    ASSERT_EQ(r.exit_code, 0) << r.command << "\n" << r.err;
    const std::vector<std::string> lines = warnings(r.err);
    EXPECT_TRUE(has_warning(lines, warning)) << "no warning \"" << warning << "\" in:\n" << r.err;
    const img::Image frame = img::load(output);

    // The oracle's square is the test's own, with what the file left out filled in as glTF
    // says: the flat normal +z (the square is flat anyway), and no maps without coordinates.
    ModelData data;
    data.parts.push_back({square(), 0});
    MaterialData material;
    material.metallic = 0.0f;
    material.roughness = 0.4f;
    if (base_color_map) {
        material.base_color_texture = 0;
        data.images.push_back(read_image(asset("models/tiled_box_color.png")));
    }
    data.materials.push_back(material);
    oracle::expect_agreement(frame, expect_model(frame, data, {-1, -1, 0}, {1, 1, 0}), name,
                             artifact_dir(LIT_SAMPLE_ID));
}

TEST(GltfModel, NoNormalsRendersWithFlatNormals) {
    expect_fallback("no-normals", {.normals = false}, "no normals: flat normals were computed",
                    true);
}

TEST(GltfModel, NoTextureCoordinatesRendersWithoutMaps) {
    expect_fallback("no-uvs", {.uvs = false}, "no texture coordinates: its textures are ignored",
                    false);
}

TEST(GltfModel, MissingTextureFileFallsBackToItsFactor) {
    expect_fallback("missing-texture", {.texture = "no_such_map.png"},
                    "texture no_such_map.png cannot be read (no such file)", false);
}

// A primitive without a material gets glTF's default, whose roughness of 1 leaves no highlight:
// said, as the bundled torus (which has none) would otherwise look unlit by the specular term.
TEST(GltfModel, APrimitiveWithoutAMaterialIsSaid) {
    const fs::path output = artifact_dir(LIT_SAMPLE_ID) / "no-material.ppm";
    const RunResult r =
        run(LIT_SAMPLE_ID, {"--headless", "--size", "64x48", "--output", output.string(), "--model",
                            asset("meshes/torus.glb").string()});
    ASSERT_EQ(r.exit_code, 0) << r.command << "\n" << r.err;
    EXPECT_TRUE(has_warning(warnings(r.err), "a primitive has no material: glTF's default "
                                             "applies, white and of roughness 1"))
        << r.err;
}

// Zooming a fitted model of any size moves the camera as for a unit-sized one: the zoom's
// limits scale with it (fixed ones held a model in kilometres at 50 units, inside it).
TEST(GltfModel, ZoomFollowsTheModelsSize) {
    for (float radius : {0.001f, 1.0f, 1000.0f}) {
        OrbitCamera c = model::camera({glm::vec3(0.0f), radius});
        const float fitted = c.distance;
        c.zoom(0.8f);
        EXPECT_FLOAT_EQ(c.distance, fitted * 0.8f) << "radius " << radius;
        c.zoom(1.0f / 0.8f);
        c.zoom(1.25f);
        EXPECT_FLOAT_EQ(c.distance, fitted * 1.25f) << "radius " << radius;
        // As far in as it goes, the whole model stays beyond the near plane.
        for (int i = 0; i < 100; ++i)
            c.zoom(0.5f);
        EXPECT_GE(c.distance - radius, c.near_plane) << "radius " << radius;
    }
}

// The file is named on the one line of the error, and the run ends with exit 1.
void expect_error(const fs::path& path, const std::string& why) {
    const RunResult r = run(
        LIT_SAMPLE_ID, {"--headless", "--validation", "--size", "64x48", "--model", path.string()});
    EXPECT_EQ(r.exit_code, 1) << r.command << "\n" << r.err;
    std::string err = r.err;
    while (!err.empty() && err.back() == '\n')
        err.pop_back();
    EXPECT_EQ(err.find('\n'), std::string::npos) << "not one line:\n" << r.err;
    EXPECT_NE(err.find(path.string()), std::string::npos) << "does not name the file: " << err;
    EXPECT_NE(err.find(why), std::string::npos) << "does not say \"" << why << "\": " << err;
}

TEST(GltfModel, TruncatedGlbIsAnError) {
    const fs::path whole = artifact_dir(LIT_SAMPLE_ID) / "broken" / "whole.glb";
    fs::create_directories(whole.parent_path());
    save_gltf(whole, square(), "square");
    std::ifstream in(whole, std::ios::binary);
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
    ASSERT_GT(bytes.size(), 100u);
    const fs::path cut = whole.parent_path() / "truncated.glb";
    std::ofstream(cut, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size() / 2));
    expect_error(cut, "cannot read model");
}

// The frame written over one of the model's own maps would destroy it: the write is refused, and
// the map is as it was.
TEST(GltfModel, TheFrameDoesNotReplaceAMapOfTheModel) {
    const fs::path dir = artifact_dir(LIT_SAMPLE_ID) / "own-map";
    fs::remove_all(dir);
    fs::copy(asset("models"), dir);
    const fs::path map = dir / "tiled_box_color.png";
    const RunResult r =
        run(LIT_SAMPLE_ID, {"--headless", "--size", "32x24", "--model",
                            (dir / "tiled_box.gltf").string(), "--output", map.string()});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err, std::string(LIT_SAMPLE_ID) + ": error: cannot write " + map.string() +
                         ": the run read it as an input\n");
    EXPECT_EQ(img::load(map).pixels, img::load(asset("models/tiled_box_color.png")).pixels);
}

TEST(GltfModel, MissingBufferFileIsAnError) {
    const fs::path path = write_square("no-bin", {});
    fs::remove(path.parent_path() / "no-bin.bin");
    expect_error(path, "cannot read model");
}

// A map that is there but cut short is not a missing map: an error, on one line, although the
// image libraries below the loader print their own complaints too.
TEST(GltfModel, TruncatedTextureFileIsAnError) {
    const fs::path path = write_square("truncated-texture", {.texture = "truncated.png"});
    std::ifstream in(asset("models/tiled_box_color.png"), std::ios::binary);
    const std::vector<char> png{std::istreambuf_iterator<char>(in), {}};
    ASSERT_GT(png.size(), 1000u);
    std::ofstream(path.parent_path() / "truncated.png", std::ios::binary).write(png.data(), 1000);
    expect_error(path, "cannot read truncated.png");
}

TEST(GltfModel, MalformedJsonIsAnError) {
    const fs::path path = artifact_dir(LIT_SAMPLE_ID) / "broken" / "malformed.gltf";
    fs::create_directories(path.parent_path());
    std::ofstream(path) << R"({"asset": {"version": "2.0"}, "meshes": [{"primitives": )";
    expect_error(path, "cannot read model");
}

// A FIFO (or a device) where a file should be would block the read for ever: the model, or the
// buffer its uri names, is an error instead.
TEST(GltfModel, NotARegularFileIsAnError) {
    const fs::path fifo = artifact_dir(LIT_SAMPLE_ID) / "broken" / "fifo.gltf";
    fs::create_directories(fifo.parent_path());
    fs::remove(fifo);
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    expect_error(fifo, "it is not a regular file");
    const fs::path bin = fifo.parent_path() / "fifo-bin.bin";
    fs::remove(bin); // the last run's FIFO, which write_square would wait to write into
    const fs::path path = write_square("fifo-bin", {});
    fs::remove(bin);
    ASSERT_EQ(mkfifo(bin.c_str(), 0600), 0);
    expect_error(path, "cannot read model");
}

// Finite positions whose bounding box's diagonal overflows a float: the frame showed the
// background alone; now the run ends on the loader's one line.
TEST(GltfModel, ModelTooFarOutToFrameIsAnError) {
    const fs::path path = write_square("far-out", {});
    std::string text;
    {
        std::ifstream in(path);
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    const std::string node = R"("nodes": [{"mesh": 0}])";
    const size_t at = text.find(node);
    ASSERT_NE(at, std::string::npos) << "write_square wrote its node otherwise";
    text.replace(at, node.size(), R"("nodes": [{"mesh": 0, "scale": [1e30, 1e30, 1e30]}])");
    std::ofstream(path) << text;
    expect_error(path, "its positions reach 1e+30 from the origin");
}

// Thousands of parts would each take their own buffers and descriptor sets: refused, by count.
TEST(GltfModel, ModelOfTooManyPartsIsAnError) {
    const fs::path path = write_square("many-parts", {});
    std::string text;
    {
        std::ifstream in(path);
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    const size_t n = model::kMaxParts + 1;
    std::string nodes = R"("nodes": [)", list;
    for (size_t i = 0; i < n; ++i) {
        nodes += std::string(i ? ", " : "") + R"({"mesh": 0})";
        list += (i ? ", " : "") + std::to_string(i);
    }
    for (const auto& [from, to] :
         {std::pair{std::string(R"("nodes": [{"mesh": 0}])"), nodes + "]"},
          std::pair{std::string(R"("nodes": [0])"), R"("nodes": [)" + list + "]"}}) {
        const size_t at = text.find(from);
        ASSERT_NE(at, std::string::npos) << "write_square wrote " << from << " otherwise";
        text.replace(at, from.size(), to);
    }
    std::ofstream(path) << text;
    expect_error(path, "it has 1025 parts, more than the 1024 this sample draws");
}

TEST(GltfModel, MissingModelFileIsAnError) {
    expect_error(artifact_dir(LIT_SAMPLE_ID) / "no_such_model.glb", "no such file");
    expect_error(artifact_dir(LIT_SAMPLE_ID), "it is a directory");
}

TEST(GltfModel, Help) {
    expect_parameters(LIT_SAMPLE_ID,
                      {"light_position", "spin", "shininess", "normal_map", "specular_map",
                       "occlusion_map", "ambient_term"},
                      {"N", "S", "O", "1", "2", "3"});
}
