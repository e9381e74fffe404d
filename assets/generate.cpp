// The asset generator: writes every texture and mesh the samples load, deterministically.
//
//   lit_assets DIR            write them into DIR (textures/, meshes/, models/)
//   lit_assets --check DIR    exit 1 naming each file in DIR that differs from what it would write
//
// Textures are procedural (integer hashes, no random state), so the same source gives the same
// pixels on every machine; the committed files in assets/ are its output.
#include "baked_scene.hpp"
#include "gltf.hpp"
#include "image_io.hpp"
#include "mesh.hpp"
#include "vk.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

namespace fs = std::filesystem;
using lit::ImageData;

namespace {

constexpr uint32_t kSize = 256; // every texture is kSize x kSize
constexpr uint32_t kTiles = 4;  // tiles per side

// A stable hash of two integers to [0, 1).
float hash(uint32_t x, uint32_t y) {
    uint32_t h = x * 374761393u + y * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return float((h ^ (h >> 16)) & 0xffffff) / float(0x1000000);
}

uint8_t byte(float v) {
    return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

ImageData image(const std::function<glm::vec3(float u, float v, uint32_t x, uint32_t y)>& f) {
    ImageData out{kSize, kSize, std::vector<uint8_t>(kSize * kSize * 4)};
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const glm::vec3 c = f((x + 0.5f) / kSize, (y + 0.5f) / kSize, x, y);
            uint8_t* p = &out.rgba[(size_t(y) * kSize + x) * 4];
            p[0] = byte(c.r);
            p[1] = byte(c.g);
            p[2] = byte(c.b);
            p[3] = 255;
        }
    return out;
}

// Where a texel lies in the tile grid: distance to the nearest grout line (in tile units) and
// which tile it is in.
struct TileCell {
    float edge; // 0 on a grout line's centre, 0.5 at a tile's centre
    uint32_t tx, ty;
};
TileCell cell(float u, float v) {
    const float fu = u * kTiles, fv = v * kTiles;
    const float du = fu - std::floor(fu), dv = fv - std::floor(fv);
    return {std::min({du, 1 - du, dv, 1 - dv}), uint32_t(fu), uint32_t(fv)};
}
constexpr float kGrout = 0.04f; // half width of the grout, in tile units
constexpr float kBevel = 0.06f; // width of a tile's rounded edge

// Height: grout at 0, tile tops at 1, a smooth bevel between.
float tile_height(float u, float v) {
    const float e = cell(u, v).edge;
    if (e < kGrout)
        return 0.0f;
    const float t = std::min(1.0f, (e - kGrout) / kBevel);
    return t * t * (3 - 2 * t);
}

ImageData tiles_color() {
    return image([](float u, float v, uint32_t x, uint32_t y) {
        const TileCell c = cell(u, v);
        if (c.edge < kGrout)
            return glm::vec3(0.55f, 0.53f, 0.50f) * (0.9f + 0.1f * hash(x, y));
        const float tint = hash(c.tx, c.ty);
        const glm::vec3 base =
            glm::mix(glm::vec3(0.70f, 0.25f, 0.15f), glm::vec3(0.85f, 0.55f, 0.25f), tint);
        return base * (0.92f + 0.08f * hash(x * 7, y * 3));
    });
}

ImageData tiles_height() {
    return image([](float u, float v, uint32_t, uint32_t) { return glm::vec3(tile_height(u, v)); });
}

// Glazed tiles shine, grout does not: exactly 1 and exactly 0, so a test can find both.
ImageData tiles_specular() {
    return image([](float u, float v, uint32_t, uint32_t) {
        return glm::vec3(cell(u, v).edge < kGrout + kBevel ? 0.0f : 1.0f);
    });
}

// Ambient light reaches the grout less: the occlusion a recess gets.
ImageData tiles_ambient() {
    return image([](float u, float v, uint32_t, uint32_t) {
        return glm::vec3(0.25f + 0.75f * tile_height(u, v));
    });
}

// An 8x8 checker with a hue across it: shows UV orientation and mip levels.
ImageData uv_checker() {
    return image([](float u, float v, uint32_t, uint32_t) {
        const bool dark = (int(u * 8) + int(v * 8)) % 2;
        const glm::vec3 hue{u, 0.4f, v};
        return dark ? hue * 0.35f : glm::mix(hue, glm::vec3(1.0f), 0.6f);
    });
}

// A wooden-looking floor with the sphere's shadow painted in for the light at baked::kLight:
// each texel's floor point is shadowed when its ray to the light hits the sphere.
ImageData floor_baked_shadow() {
    return image([](float u, float v, uint32_t x, uint32_t y) {
        const float plank = std::floor(v * 8);
        glm::vec3 c = glm::mix(glm::vec3(0.55f, 0.40f, 0.25f), glm::vec3(0.70f, 0.52f, 0.33f),
                               hash(uint32_t(plank), 11)) *
                      (0.93f + 0.07f * hash(x / 4, y));
        if (v * 8 - plank < 0.03f)
            c *= 0.6f; // the gap between planks
        // Texel -> floor point, as the floor's UVs map it (u along +X, v along +Z).
        const glm::vec3 p{(2 * u - 1) * baked::kFloorHalf, 0, (2 * v - 1) * baked::kFloorHalf};
        const glm::vec3 d = glm::normalize(baked::kLight - p);
        const glm::vec3 oc = p - baked::kSphereCentre;
        const float b = glm::dot(oc, d);
        const float disc = b * b - (glm::dot(oc, oc) - baked::kSphereRadius * baked::kSphereRadius);
        if (disc > 0 && -b - std::sqrt(disc) > 0)
            c *= baked::kShadowFactor;
        return c;
    });
}

// The tiles' normal map, from the height map as 15_bump_to_normal computes it (central
// differences, clamped at the border, strength 4), in glTF's tangent space: x along u, y up the
// image, stored as n / 2 + 0.5.
ImageData tiles_normal() {
    const auto height = [](int x, int y) {
        x = std::clamp(x, 0, int(kSize) - 1);
        y = std::clamp(y, 0, int(kSize) - 1);
        return tile_height((x + 0.5f) / kSize, (y + 0.5f) / kSize);
    };
    return image([&](float, float, uint32_t x, uint32_t y) {
        const int i = int(x), j = int(y);
        const float du = (height(i + 1, j) - height(i - 1, j)) / 2;
        const float dv = (height(i, j + 1) - height(i, j - 1)) / 2;
        return glm::normalize(glm::vec3(-4.0f * du, 4.0f * dv, 1.0f)) * 0.5f + 0.5f;
    });
}

// glTF's metallic-roughness map: roughness in green, metalness in blue. The glazed tops are
// smooth, the bevels less so, the grout fully rough; nothing is metal.
ImageData tiles_metallic_roughness() {
    return image([](float u, float v, uint32_t, uint32_t) {
        const float e = cell(u, v).edge;
        const float roughness = e < kGrout ? 1.0f : e < kGrout + kBevel ? 0.6f : 0.2f;
        return glm::vec3(0.0f, roughness, 0.0f);
    });
}

struct TextureAsset {
    const char* name;
    ImageData (*make)();
};
const TextureAsset kTextures[] = {
    {"tiles_color.png", tiles_color},       {"tiles_height.png", tiles_height},
    {"tiles_specular.png", tiles_specular}, {"tiles_ambient.png", tiles_ambient},
    {"uv_checker.png", uv_checker},         {"floor_baked_shadow.png", floor_baked_shadow}};

lit::MeshData slab() { // a tile slab: a flat box, its top face carrying the whole texture
    lit::MeshData m = lit::make_cube(1.0f);
    for (lit::Vertex& v : m.vertices)
        v.position.y *= 0.1f;
    return m;
}
struct MeshAsset {
    const char* name;
    std::function<lit::MeshData()> make;
};
const MeshAsset kMeshes[] = {{"sphere.glb", [] { return lit::make_sphere(1.0f, 48, 24); }},
                             {"plane.glb", [] { return lit::make_plane(1.0f, 1); }},
                             {"cube.glb", [] { return lit::make_cube(1.0f); }},
                             {"torus.glb", [] { return lit::make_torus(0.7f, 0.3f, 48, 24); }},
                             {"slab.glb", slab}};

// A cube of side 2 with its edges and corners rounded (radius kRound): each face a grid whose
// points are pushed out from the inner box of side 2 (1 - kRound), so the faces stay flat in the
// middle and turn smoothly into their neighbours. Every face carries the whole texture, with
// tangents from its UVs.
lit::MeshData rounded_box() {
    constexpr float kRound = 0.3f;
    constexpr int kBend = 3, kFlat = 4; // grid steps across each rounded strip and the flat part
    // Grid coordinates along a face: the flat part evenly, the rounded strips at even angles
    // (the strip of a face covers 45 degrees of its edge's 90).
    std::vector<float> s;
    for (int k = kBend; k > 0; --k)
        s.push_back(-(1 - kRound) - kRound * std::tan(float(k) / kBend * 0.7853982f));
    for (int k = 0; k <= kFlat; ++k)
        s.push_back(-(1 - kRound) + 2 * (1 - kRound) * float(k) / kFlat);
    for (int k = 1; k <= kBend; ++k)
        s.push_back((1 - kRound) + kRound * std::tan(float(k) / kBend * 0.7853982f));
    const uint32_t n = uint32_t(s.size());

    lit::MeshData mesh;
    // Each face: its normal, the direction of increasing u and that of increasing v (down the
    // image). u x v = -normal on every face, so the triangles below wind counter-clockwise seen
    // from outside.
    const glm::vec3 faces[6][3] = {
        {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},
        {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},   {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}}};
    for (const auto& f : faces) {
        const uint32_t first = uint32_t(mesh.vertices.size());
        for (uint32_t j = 0; j < n; ++j)
            for (uint32_t i = 0; i < n; ++i) {
                const glm::vec3 p = f[0] + s[i] * f[1] + s[j] * f[2];
                const glm::vec3 inner =
                    glm::clamp(p, glm::vec3(-(1 - kRound)), glm::vec3(1 - kRound));
                const glm::vec3 out = glm::normalize(p - inner);
                lit::Vertex v;
                v.position = inner + kRound * out;
                v.normal = out;
                v.uv = {(s[i] + 1) / 2, (s[j] + 1) / 2};
                mesh.vertices.push_back(v);
            }
        for (uint32_t j = 0; j + 1 < n; ++j)
            for (uint32_t i = 0; i + 1 < n; ++i) {
                const uint32_t a = first + j * n + i, b = a + 1, c = a + n, d = c + 1;
                // u right, v down the face as seen from outside: a b / c d, counter-clockwise.
                mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
            }
    }
    lit::generate_tangents(mesh);
    return mesh;
}

// The bundled glTF model: the rounded box with the tiles' four maps, beside it in models/.
struct ModelMap {
    const char* file;
    ImageData (*make)();
};
const ModelMap kModelMaps[] = {{"tiled_box_color.png", tiles_color},
                               {"tiled_box_normal.png", tiles_normal},
                               {"tiled_box_metallic_roughness.png", tiles_metallic_roughness},
                               {"tiled_box_occlusion.png", tiles_ambient}};
constexpr const char* kModel = "tiled_box.gltf";

lit::MaterialFiles model_material(const fs::path& dir) {
    lit::MaterialFiles m;
    m.factors.name = "tiles";
    m.factors.metallic = 0.0f;
    m.factors.roughness = 1.0f;
    m.base_color = dir / kModelMaps[0].file;
    m.normal = dir / kModelMaps[1].file;
    m.metallic_roughness = dir / kModelMaps[2].file;
    m.occlusion = dir / kModelMaps[3].file;
    return m;
}

std::vector<char> bytes_of(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

int generate(const fs::path& dir, bool check) {
    int differing = 0;
    fs::create_directories(dir / "textures");
    fs::create_directories(dir / "meshes");
    const fs::path scratch = fs::temp_directory_path() / ("lit-assets-" + std::to_string(getpid()));
    fs::create_directories(scratch);
    fs::create_directories(dir / "models");
    auto texture = [&](const fs::path& path, const ImageData& pixels) {
        if (!check) {
            lit::write_image(path, pixels.width, pixels.height, pixels.rgba);
            return;
        }
        // Compare pixels, not bytes: another libpng may compress the same pixels differently.
        try {
            const ImageData current = lit::read_image(path);
            if (current.width != pixels.width || current.height != pixels.height ||
                current.rgba != pixels.rgba) {
                std::fprintf(stderr, "out of date: %s\n", path.c_str());
                ++differing;
            }
        } catch (const lit::Error& e) {
            std::fprintf(stderr, "%s\n", e.what());
            ++differing;
        }
    };
    for (const TextureAsset& t : kTextures)
        texture(dir / "textures" / t.name, t.make());
    for (const ModelMap& m : kModelMaps)
        texture(dir / "models" / m.file, m.make());
    for (const MeshAsset& m : kMeshes) {
        const fs::path path = dir / "meshes" / m.name;
        const fs::path target = check ? scratch / m.name : path;
        lit::save_gltf(target, m.make(), fs::path(m.name).stem().string());
        if (check && bytes_of(target) != bytes_of(path)) {
            std::fprintf(stderr, "out of date: %s\n", path.c_str());
            ++differing;
        }
    }
    // The model's .gltf and .bin are compared as bytes; its maps, above, as pixels. In --check
    // mode it is written beside copies of the maps, so its relative references are the same.
    const fs::path model_dir = check ? scratch / "models" : dir / "models";
    fs::create_directories(model_dir);
    if (check)
        for (const ModelMap& m : kModelMaps)
            if (fs::exists(dir / "models" / m.file))
                fs::copy_file(dir / "models" / m.file, model_dir / m.file);
    const lit::MaterialFiles material = model_material(model_dir);
    lit::save_gltf(model_dir / kModel, rounded_box(), "tiled_box", &material);
    if (check)
        for (const char* file : {kModel, "tiled_box.bin"})
            if (bytes_of(model_dir / file) != bytes_of(dir / "models" / file)) {
                std::fprintf(stderr, "out of date: %s\n", (dir / "models" / file).c_str());
                ++differing;
            }
    fs::remove_all(scratch);
    if (check && differing)
        std::fprintf(stderr,
                     "%d asset(s) differ from the generator's output: rebuild the "
                     "`assets` target\n",
                     differing);
    return differing ? 1 : 0;
}

} // namespace

int main(int argc, char** argv) {
    const bool check = argc == 3 && std::string(argv[1]) == "--check";
    if (argc != 2 + check) {
        std::fprintf(stderr, "usage: lit_assets [--check] DIR\n");
        return 2;
    }
    try {
        return generate(argv[argc - 1], check);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lit_assets: %s\n", e.what());
        return 1;
    }
}
