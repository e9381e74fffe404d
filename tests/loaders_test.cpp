// The image and glTF loaders, the mip chain and the tangent generator, on the bundled assets
// and on small files made here, including every bad-file case the loaders must name.
#include "gltf.hpp"
#include "image_io.hpp"
#include "texture.hpp"
#include "vk.hpp"

#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <zlib.h>

using namespace lit;
namespace fs = std::filesystem;

namespace {

const fs::path kAssets = LIT_SOURCE_ASSET_DIR;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(LIT_ARTIFACT_DIR) / "loaders";
    fs::create_directories(dir);
    return dir / name;
}

void write_file(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// The message of the Error `f` throws ("" when it does not throw).
template <typename F>
std::string error_of(F f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

std::string base64(const std::string& in) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < in.size(); i += 3) {
        uint32_t n = uint8_t(in[i]) << 16;
        if (i + 1 < in.size())
            n |= uint8_t(in[i + 1]) << 8;
        if (i + 2 < in.size())
            n |= uint8_t(in[i + 2]);
        out += table[(n >> 18) & 63];
        out += table[(n >> 12) & 63];
        out += i + 1 < in.size() ? table[(n >> 6) & 63] : '=';
        out += i + 2 < in.size() ? table[n & 63] : '=';
    }
    return out;
}

// The bytes of `values` as a buffer holds them (little-endian, as is this machine).
template <typename T>
std::string bytes_of(std::initializer_list<T> values) {
    return {reinterpret_cast<const char*>(std::data(values)), values.size() * sizeof(T)};
}

// A .gltf of one mesh drawn by `nodes` (the scene is node 0), whose primitive reads `attributes`
// through `accessors` and `views` of one embedded buffer holding `data`; `primitive_extra` is
// spliced into the primitive, `extra` into the root object (materials, images).
std::string mesh_gltf(const std::string& data, const std::string& attributes,
                      const std::string& accessors, const std::string& views,
                      const std::string& nodes = R"([{"mesh": 0}])",
                      const std::string& primitive_extra = "", const std::string& extra = "") {
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
              "nodes": )" +
           nodes + R"(, "meshes": [{"primitives": [{"attributes": {)" + attributes + "}" +
           primitive_extra + R"(}]}], "accessors": [)" + accessors + R"(], "bufferViews": [)" +
           views + R"(], "buffers": [{"byteLength": )" + std::to_string(data.size()) +
           R"(, "uri": "data:application/octet-stream;base64,)" + base64(data) + R"("}])" + extra +
           "}";
}

// One triangle's positions, (0, 0, 0), (1, 0, 0), (0, 1, 0), and optionally UVs, as mesh_gltf.
std::string triangle_gltf(bool with_uvs, const std::string& primitive_extra = "",
                          const std::string& extra = "",
                          const std::string& nodes = R"([{"mesh": 0}])") {
    std::string data = bytes_of<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
    if (with_uvs)
        data += bytes_of<float>({0, 0, 1, 0, 0, 1});
    std::string attributes = R"("POSITION": 0)";
    std::string accessors =
        R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
            "min": [0, 0, 0], "max": [1, 1, 0]})";
    std::string views = R"({"buffer": 0, "byteOffset": 0, "byteLength": 36})";
    if (with_uvs) {
        attributes += R"(, "TEXCOORD_0": 1)";
        accessors += R"(, {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"})";
        views += R"(, {"buffer": 0, "byteOffset": 36, "byteLength": 24})";
    }
    return mesh_gltf(data, attributes, accessors, views, nodes, primitive_extra, extra);
}

// `text` with its first `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    return text.replace(text.find(from), from.size(), to);
}

} // namespace

TEST(ImageLoader, ReadsTheBundledTextures) {
    for (const char* name : {"tiles_color.png", "tiles_height.png", "tiles_specular.png",
                             "tiles_ambient.png", "uv_checker.png", "floor_baked_shadow.png"}) {
        const ImageData image = read_image(kAssets / "textures" / name);
        EXPECT_EQ(image.width, 256u) << name;
        EXPECT_EQ(image.height, 256u) << name;
        EXPECT_EQ(image.rgba.size(), 256u * 256u * 4u) << name;
    }
}

TEST(ImageLoader, OtherFormatsRoundTrip) {
    ImageData image{4, 2, {}};
    for (int i = 0; i < 8; ++i)
        image.rgba.insert(image.rgba.end(), {uint8_t(i * 30), uint8_t(255 - i * 30), 128, 255});
    // Radiance HDR holds no alpha: the colour alone is written, and reads back opaque. SGI's
    // writer writes only to a named file, not to memory as the others do.
    for (const char* ext : {".tif", ".exr", ".png", ".hdr", ".sgi"}) {
        const fs::path path = scratch(std::string("roundtrip") + ext);
        write_image(path, image.width, image.height, image.rgba);
        const ImageData back = read_image(path);
        ASSERT_EQ(back.width, 4u) << ext;
        ASSERT_EQ(back.height, 2u) << ext;
        for (size_t i = 0; i < image.rgba.size(); ++i)
            EXPECT_NEAR(int(back.rgba[i]), int(image.rgba[i]), 1) << ext << " byte " << i;
    }
    // JPEG is lossy: close, not equal.
    const fs::path jpg = scratch("roundtrip.jpg");
    write_image(jpg, image.width, image.height, image.rgba);
    EXPECT_EQ(read_image(jpg).width, 4u);
    // JPEG 2000 as a bare codestream (.j2k): Debian's OpenImageIO reports success and writes
    // nothing. Whatever a writer does, a write that returns leaves a file that reads back, and one
    // that fails leaves none.
    const fs::path j2k = scratch("roundtrip.j2k");
    fs::remove(j2k);
    const std::string why =
        error_of([&] { write_image(j2k, image.width, image.height, image.rgba); });
    if (why.empty())
        EXPECT_EQ(read_image(j2k).width, 4u);
    else
        EXPECT_FALSE(fs::exists(j2k)) << why;
    // HEIF, lossy too, in the codec its extension names: HEVC for .heic, AV1 for .avif.
    for (const auto& [ext, brand] : {std::pair{".heic", "heic"}, std::pair{".avif", "avif"}}) {
        const fs::path path = scratch(std::string("roundtrip") + ext);
        write_image(path, image.width, image.height, image.rgba);
        EXPECT_EQ(read_file(path).substr(8, 4), brand) << ext << ": the ftyp box's major brand";
        EXPECT_EQ(read_image(path).width, 4u) << ext;
    }
}

TEST(ImageWriter, WhatAFormatCannotHoldIsNamedAndLeavesNoFile) {
    struct Case {
        const char* name;
        uint32_t width, height;
        const char* why; // in the message
    };
    // WebP's sides end at 16383; OpenImageIO's GIF writer crashes past 2^24 pixels.
    for (const Case& c : {Case{"wide.webp", 16384, 1, "WebP"},
                          Case{"large.gif", 4097, 4096, "GIF output holds at most 16777216"}}) {
        const fs::path path = scratch(c.name);
        fs::remove(path);
        const std::string why = error_of([&] {
            write_image(path, c.width, c.height,
                        std::vector<uint8_t>(size_t(c.width) * c.height * 4, 200));
        });
        EXPECT_NE(why.find("cannot write " + path.string() + ": "), std::string::npos) << why;
        EXPECT_NE(why.find(c.why), std::string::npos) << why;
        EXPECT_EQ(why.find(".partial"), std::string::npos) << "names the temporary file: " << why;
        EXPECT_FALSE(fs::exists(path)) << c.name;
        for (const auto& entry : fs::directory_iterator(path.parent_path()))
            EXPECT_FALSE(entry.path().filename().string().starts_with("." + std::string(c.name)))
                << "left behind: " << entry.path();
    }
    // Known before rendering, from the size alone.
    EXPECT_NE(error_of([] {
                  check_writable(scratch("early.gif"), 8192, 8192);
              }).find("GIF output holds at most"),
              std::string::npos);
    EXPECT_EQ(error_of([] { check_writable(scratch("early.gif"), 4096, 4096); }), "");
}

// The image goes to a file of its own beside the one asked for, then takes its name: a link
// left where that file could be guessed to be (another user's, in a shared directory) is not
// written through.
TEST(ImageWriter, WritesThroughNoLinkLeftBesideTheFile) {
    const fs::path dir = scratch("links");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path target = dir / "someone-elses.txt";
    std::ofstream(target) << "kept";
    fs::create_symlink(target, dir / ".frame.png.partial");
    const ImageData image{2, 2, std::vector<uint8_t>(16, 99)};
    write_image(dir / "frame.png", image.width, image.height, image.rgba);
    std::ifstream in(target);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "kept");
    EXPECT_FALSE(fs::is_symlink(dir / "frame.png"));
    EXPECT_EQ(read_image(dir / "frame.png").rgba, image.rgba);
}

// A file whose name is as long as a name can be (255 bytes) is written: its partial file's name
// cannot add to the name.
TEST(ImageWriter, TheLongestNameIsWritten) {
    const fs::path path = scratch(std::string(251, 'n') + ".png");
    fs::remove(path);
    const ImageData image{2, 2, std::vector<uint8_t>(16, 99)};
    write_image(path, image.width, image.height, image.rgba);
    EXPECT_EQ(read_image(path).rgba, image.rgba);
    fs::remove(path);
}

TEST(ImageWriter, PngIsLosslessAndWellFormed) {
    // Gradients, noise and varying alpha, at a width that is no multiple of anything: every
    // byte must come back, through stb_image, exactly as written.
    ImageData image{67, 45, {}};
    uint32_t noise = 12345;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            noise = noise * 1103515245u + 12345u;
            image.rgba.insert(image.rgba.end(), {uint8_t(x * 3), uint8_t(y * 5 + x),
                                                 uint8_t(noise >> 16), uint8_t(255 - y)});
        }
    const fs::path path = scratch("lossless.png");
    write_image(path, image.width, image.height, image.rgba);
    const ImageData back = read_image(path);
    ASSERT_EQ(back.width, image.width);
    ASSERT_EQ(back.height, image.height);
    EXPECT_TRUE(back.rgba == image.rgba) << "the PNG does not hold the pixels written";

    // The chunks a strict reader (libpng, a browser) checks: IHDR first with the size, 8-bit
    // RGBA; IEND last; and each chunk's CRC-32 over its type and data, as the PNG standard has
    // it (stb_image, above, does not check CRCs).
    const std::string png = read_file(path);
    ASSERT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    auto be32 = [&](size_t at) {
        uint32_t v = 0;
        for (size_t i = 0; i < 4; ++i)
            v = v << 8 | uint8_t(png[at + i]);
        return v;
    };
    std::vector<std::string> types;
    for (size_t at = 8; at + 12 <= png.size();) {
        const uint32_t length = be32(at);
        ASSERT_LE(at + 12 + length, png.size()) << "chunk " << types.size() << " overruns";
        types.push_back(png.substr(at + 4, 4));
        const auto* covered = reinterpret_cast<const Bytef*>(png.data() + at + 4);
        EXPECT_EQ(be32(at + 8 + length), uint32_t(crc32(0, covered, length + 4)))
            << types.back() << " chunk's CRC";
        if (types.back() == "IHDR") {
            EXPECT_EQ(be32(at + 8), image.width);
            EXPECT_EQ(be32(at + 12), image.height);
            EXPECT_EQ(png.substr(at + 16, 2), std::string("\x08\x06", 2)) << "8-bit RGBA";
        }
        at += 12 + length;
    }
    ASSERT_FALSE(types.empty());
    EXPECT_EQ(types.front(), "IHDR");
    EXPECT_EQ(types.back(), "IEND");
}

TEST(ImageLoader, BadFilesAreNamed) {
    const fs::path missing = scratch("missing.png");
    fs::remove(missing);
    EXPECT_NE(error_of([&] { read_image(missing); }).find(missing.string() + ": no such file"),
              std::string::npos);

    const fs::path empty = scratch("empty.png");
    write_file(empty, "");
    EXPECT_NE(error_of([&] { read_image(empty); }).find("empty.png: the file is empty"),
              std::string::npos);

    // An 8-bit PNG cut short: inside its header chunk, in the length and the type of the chunk
    // after it (bytes 33-40), in its image data, and before its last chunk; or with its image
    // data damaged.
    const std::string png = read_file(kAssets / "textures" / "tiles_color.png");
    const fs::path truncated = scratch("truncated.png");
    for (const size_t cut :
         {size_t(20), size_t(35), size_t(39), size_t(200), png.size() / 2, png.size() - 12}) {
        write_file(truncated, png.substr(0, cut));
        EXPECT_EQ(error_of([&] { read_image(truncated); }),
                  "cannot read " + truncated.string() + ": the PNG data is cut short")
            << cut;
    }
    std::string damaged_png = png;
    damaged_png[200] ^= '\xff'; // inside the deflated image data
    damaged_png[201] ^= '\x55';
    const fs::path damaged = scratch("damaged.png");
    write_file(damaged, damaged_png);
    const std::string why = error_of([&] { read_image(damaged); });
    EXPECT_TRUE(why.starts_with("cannot read " + damaged.string() + ": the PNG data is damaged ("))
        << why;

    // JPEG's decoder goes on past the end of a cut file, greying the rest, and says so only as a
    // warning: still an error here.
    ImageData noise{64, 64, {}};
    for (uint32_t i = 0; i < 64 * 64; ++i)
        noise.rgba.insert(noise.rgba.end(), {uint8_t(i * 37), uint8_t(i * 11), uint8_t(i), 255});
    const fs::path whole_jpg = scratch("whole.jpg"), cut_jpg = scratch("cut.jpg");
    write_image(whole_jpg, noise.width, noise.height, noise.rgba);
    const std::string jpg = read_file(whole_jpg);
    write_file(cut_jpg, jpg.substr(0, jpg.size() * 3 / 5));
    EXPECT_NE(error_of([&] { read_image(cut_jpg); }).find("cut.jpg"), std::string::npos);

    // Only the reader of the file's extension tries it: OpenImageIO would try every reader in
    // turn, and some read the whole file to refuse it (minutes, for a large file of zeros).
    const fs::path text = scratch("notes.txt");
    write_file(text, "not an image at all\n");
    EXPECT_EQ(error_of([&] { read_image(text); }),
              "cannot read " + text.string() + ": no image format for its extension");
    const fs::path zeros = scratch("zeros.tif");
    write_file(zeros, std::string(4096, '\0'));
    const std::string tiff = error_of([&] { read_image(zeros); });
    EXPECT_NE(tiff.find("zeros.tif: Could not open file: Not a TIFF"), std::string::npos) << tiff;

    const fs::path fifo = scratch("fifo.png"); // reading it would wait for a writer for ever
    fs::remove(fifo);
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_NE(error_of([&] { read_image(fifo); }).find("fifo.png: it is not a regular file"),
              std::string::npos);
}

// A small file can claim a huge image: its size is checked from the header, before the pixels
// are decoded (a 40000x40000 PNG took 19 GB and two minutes to fail).
TEST(ImageLoader, HugeImagesAreRefusedFromTheirHeader) {
    auto be32 = [](uint32_t v) {
        return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    };
    auto le32 = [](uint32_t v) {
        return std::string{char(v), char(v >> 8), char(v >> 16), char(v >> 24)};
    };
    // A PNG signature and IHDR (8-bit RGB) and nothing else; a PPM header; a BMP's two headers
    // (OpenImageIO reads it).
    const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + "IHDR" + be32(40000) +
                            be32(40000) + std::string("\x08\x02\0\0\0", 5) + be32(0) +
                            std::string(64, '\0');
    const std::string ppm = "P6\n40000 40000\n255\n" + std::string(64, '\0');
    const std::string bmp = "BM" + le32(54 + 64) + le32(0) + le32(54) + le32(40) + le32(40000) +
                            le32(40000) + std::string("\x01\0\x18\0", 4) + le32(0) + le32(0) +
                            le32(2835) + le32(2835) + le32(0) + le32(0) + std::string(64, '\0');
    for (const auto& [name, bytes] :
         {std::pair{"huge.png", png}, std::pair{"huge.ppm", ppm}, std::pair{"huge.bmp", bmp}}) {
        const fs::path path = scratch(name);
        write_file(path, bytes);
        const std::string why = error_of([&] { read_image(path); });
        EXPECT_NE(why.find(std::string(name) + ": it is 40000x40000, larger than 16384 pixels"),
                  std::string::npos)
            << why;
    }
}

// The suite's own PPM (binary, 8-bit) is read directly; the other kinds (ASCII, a comment in the
// header, 16-bit) by OpenImageIO, the same red pixel each.
TEST(ImageLoader, EveryKindOfPpmIsRead) {
    for (const auto& [name, bytes] :
         {std::pair{"p6.ppm", std::string("P6 1 1 255\n\xff\0\0", 14)},
          std::pair{"ascii.ppm", std::string("P3\n1 1\n255\n255 0 0\n")},
          std::pair{"comment.ppm", std::string("P6\n# by hand\n1 1\n255\n\xff\0\0", 24)},
          std::pair{"deep.ppm", std::string("P6 1 1 65535\n\xff\xff\0\0\0\0", 19)}}) {
        const fs::path path = scratch(name);
        write_file(path, bytes);
        ImageData image;
        EXPECT_EQ(error_of([&] { image = read_image(path); }), "") << name;
        EXPECT_EQ(image.rgba, (std::vector<uint8_t>{255, 0, 0, 255})) << name;
    }
    const fs::path empty = scratch("none.ppm");
    write_file(empty, "P6 0 0 255\n");
    EXPECT_TRUE(error_of([&] { read_image(empty); }).ends_with("none.ppm: it has no pixels"));
}

TEST(ImageLoader, DecodesFromMemory) {
    const std::string png = read_file(kAssets / "textures" / "uv_checker.png");
    const ImageData a =
        decode_image({reinterpret_cast<const uint8_t*>(png.data()), png.size()}, "uv_checker.png");
    const ImageData b = read_image(kAssets / "textures" / "uv_checker.png");
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_FALSE(error_of([] { decode_image({}, "nothing.png"); }).empty());
}

TEST(MipChain, HalvesDownToOneTexelAveragingBlocks) {
    ImageData base{4, 2, {}};
    // Level 1 texel 0 averages texels (0,0) (1,0) (0,1) (1,1): red 0, 10, 20, 31 -> 15.25 -> 15.
    const uint8_t red[8] = {0, 10, 100, 200, 20, 31, 50, 50};
    for (uint8_t r : red)
        base.rgba.insert(base.rgba.end(), {r, 0, 0, 255});
    const std::vector<ImageData> levels = mip_chain(base);
    ASSERT_EQ(levels.size(), 3u); // 4x2, 2x1, 1x1
    EXPECT_EQ(levels[1].width, 2u);
    EXPECT_EQ(levels[1].height, 1u);
    EXPECT_EQ(levels[1].rgba[0], 15);
    EXPECT_EQ(levels[1].rgba[4], 100); // (100 + 200 + 50 + 50) / 4
    EXPECT_EQ(levels[2].rgba[0], 58);  // (15 + 100 + 15 + 100 + 2) / 4, a side of 1 read twice
    EXPECT_EQ(mip_chain(read_image(kAssets / "textures" / "uv_checker.png")).size(), 9u);
}

TEST(GltfLoader, BundledMeshesMatchTheirGenerators) {
    struct Case {
        const char* file;
        MeshData expected;
    };
    const Case cases[] = {{"sphere.glb", make_sphere(1.0f, 48, 24)},
                          {"cube.glb", make_cube(1.0f)},
                          {"plane.glb", make_plane(1.0f, 1)},
                          {"torus.glb", make_torus(0.7f, 0.3f, 48, 24)}};
    for (const Case& c : cases) {
        const ModelData model = load_gltf(kAssets / "meshes" / c.file);
        ASSERT_EQ(model.parts.size(), 1u) << c.file;
        const MeshData& mesh = model.parts[0].mesh;
        ASSERT_EQ(mesh.vertices.size(), c.expected.vertices.size()) << c.file;
        EXPECT_EQ(mesh.indices, c.expected.indices) << c.file;
        for (size_t i = 0; i < mesh.vertices.size(); ++i) {
            EXPECT_EQ(mesh.vertices[i].position, c.expected.vertices[i].position) << c.file << i;
            const glm::vec4 got = mesh.vertices[i].tangent, want = c.expected.vertices[i].tangent;
            EXPECT_LT(glm::length(got - want), 1e-5f) << c.file << " vertex " << i;
        }
        EXPECT_TRUE(model.warnings.empty()) << c.file << ": " << model.warnings[0];
    }
}

TEST(GltfLoader, TextFormatRoundTrips) {
    const fs::path path = scratch("torus.gltf");
    const MeshData torus = make_torus(0.7f, 0.3f, 12, 8); // sides at 0, 90, 180, 270 degrees
    save_gltf(path, torus, "torus");
    const ModelData model = load_gltf(path);
    ASSERT_EQ(model.parts.size(), 1u);
    EXPECT_EQ(model.parts[0].mesh.indices, torus.indices);
    EXPECT_NEAR(model.bounds_max.x, 1.0f, 1e-5f);
    EXPECT_NEAR(model.bounds_min.y, -0.3f, 1e-5f);
}

// Under a mirroring node (x scaled by -1) the file's tangents, transformed, must give the frame
// that tangents made from the mirrored geometry give: the bitangent flips with the mirror.
TEST(GltfLoader, MirroredNodeKeepsTheTangentFrame) {
    const fs::path path = scratch("mirrored.gltf");
    save_gltf(path, make_plane(1.0f, 2), "plane");
    std::string json = read_file(path);
    const size_t at = json.find(R"("mesh": 0,)");
    ASSERT_NE(at, std::string::npos) << json;
    json.insert(at, R"("scale": [-1, 1, 1], )");
    write_file(path, json);
    const ModelData model = load_gltf(path);
    ASSERT_EQ(model.parts.size(), 1u);
    const MeshData& loaded = model.parts[0].mesh;
    // The winding turns with the mirror, so each triangle still faces along its normals: the GPU
    // culls the others as back faces.
    for (size_t t = 0; t + 2 < loaded.indices.size(); t += 3) {
        const glm::vec3 a = loaded.vertices[loaded.indices[t]].position,
                        b = loaded.vertices[loaded.indices[t + 1]].position,
                        c = loaded.vertices[loaded.indices[t + 2]].position;
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), loaded.vertices[loaded.indices[t]].normal), 0)
            << "triangle " << t / 3 << " is wound backwards";
    }
    MeshData made = loaded;
    generate_tangents(made);
    ASSERT_EQ(made.vertices.size(), loaded.vertices.size());
    for (size_t i = 0; i < loaded.vertices.size(); ++i) {
        const glm::vec4 t = loaded.vertices[i].tangent, u = made.vertices[i].tangent;
        EXPECT_NEAR(glm::dot(glm::vec3(t), glm::vec3(u)), 1.0f, 1e-4f) << "vertex " << i;
        EXPECT_EQ(t.w, u.w) << "vertex " << i << ": the bitangent is flipped";
    }
}

// A node's translation, rotation and scale apply as T R S, and a matrix is read column by column.
// Both nodes below scale x by 2, turn 90 degrees about +z ((x, y) -> (-y, x)) and move by (1, 2,
// 3).
TEST(GltfLoader, ARotatedNodeTurnsItsMesh) {
    const glm::vec3 want[3] = {
        {1, 2, 3}, // (0, 0, 0), moved
        {1, 4, 3}, // (1, 0, 0) -> (2, 0, 0) -> (0, 2, 0) -> (1, 4, 3)
        {0, 2, 3}, // (0, 1, 0) -> (0, 1, 0) -> (-1, 0, 0) -> (0, 2, 3)
    };
    for (const std::string node : {
             R"({"mesh": 0, "translation": [1, 2, 3], "rotation": [0, 0, 0.70710678, 0.70710678],
                 "scale": [2, 1, 1]})",
             // Columns: x -> (0, 2, 0), y -> (-1, 0, 0), z -> z, and the translation.
             R"({"mesh": 0, "matrix": [0, 2, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]})"}) {
        const fs::path path = scratch("turned.gltf");
        write_file(path, triangle_gltf(false, "", "", "[" + node + "]"));
        const MeshData mesh = load_gltf(path).parts.at(0).mesh;
        ASSERT_EQ(mesh.vertices.size(), 3u) << node;
        for (size_t i = 0; i < 3; ++i)
            EXPECT_LT(glm::length(mesh.vertices[i].position - want[i]), 1e-5f)
                << node << "\nvertex " << i;
    }
}

// A child's transform applies first, then its parent's: the child scales by 2 and the parent
// moves by (5, 0, 0), so (1, 0, 0) lands at (7, 0, 0); moved first and then scaled it would be
// at (12, 0, 0), and without the child's scale at (6, 0, 0).
TEST(GltfLoader, AChildNodeIsPlacedWithinItsParent) {
    const fs::path path = scratch("child.gltf");
    write_file(path, triangle_gltf(false, "", "",
                                   R"([{"children": [1], "translation": [5, 0, 0]},
                                       {"mesh": 0, "scale": [2, 2, 2]}])"));
    const MeshData mesh = load_gltf(path).parts.at(0).mesh;
    ASSERT_EQ(mesh.vertices.size(), 3u);
    EXPECT_EQ(mesh.vertices[0].position, glm::vec3(5, 0, 0));
    EXPECT_EQ(mesh.vertices[1].position, glm::vec3(7, 0, 0));
    EXPECT_EQ(mesh.vertices[2].position, glm::vec3(5, 2, 0));
}

// A triangle in the plane x + y = 1, its normals (1, 1, 0) / sqrt(2) in one buffer view after
// its positions, or interleaved with them (each vertex's position then normal, 24 bytes).
std::string slanted_triangle_gltf(bool interleaved, const std::string& nodes) {
    const float n = 0.70710678f;
    const std::string positions = R"("componentType": 5126, "count": 3, "type": "VEC3")";
    const std::string bounds = R"(, "min": [0, 0, 0], "max": [1, 1, 1])";
    if (interleaved)
        return mesh_gltf(bytes_of<float>({1, 0, 0, n, n, 0, 0, 1, 0, n, n, 0, 0, 1, 1, n, n, 0}),
                         R"("POSITION": 0, "NORMAL": 1)",
                         R"({"bufferView": 0, )" + positions + bounds +
                             R"(}, {"bufferView": 0, "byteOffset": 12, )" + positions + "}",
                         R"({"buffer": 0, "byteLength": 72, "byteStride": 24})", nodes);
    return mesh_gltf(bytes_of<float>({1, 0, 0, 0, 1, 0, 0, 1, 1, n, n, 0, n, n, 0, n, n, 0}),
                     R"("POSITION": 0, "NORMAL": 1)",
                     R"({"bufferView": 0, )" + positions + bounds + R"(}, {"bufferView": 1, )" +
                         positions + "}",
                     R"({"buffer": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 36})",
                     nodes);
}

// Attributes interleaved in one buffer view are read a byteStride apart, not an element apart.
TEST(GltfLoader, InterleavedAttributesAreReadAtTheirStride) {
    const fs::path path = scratch("interleaved.gltf");
    write_file(path, slanted_triangle_gltf(true, R"([{"mesh": 0}])"));
    const MeshData mesh = load_gltf(path).parts.at(0).mesh;
    ASSERT_EQ(mesh.vertices.size(), 3u);
    const glm::vec3 want[3] = {{1, 0, 0}, {0, 1, 0}, {0, 1, 1}};
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(mesh.vertices[i].position, want[i]) << i;
        EXPECT_LT(glm::length(mesh.vertices[i].normal - glm::normalize(glm::vec3(1, 1, 0))), 1e-6f)
            << i;
    }
}

// Normals turn by the inverse transpose: x scaled by 4 moves the plane x + y = 1 to x / 4 + y =
// 1, whose normal is normalize(1/4, 1, 0), still perpendicular to the triangle (the node's own
// matrix would give normalize(4, 1, 0)).
TEST(GltfLoader, ANonUniformScaleKeepsNormalsPerpendicular) {
    const fs::path path = scratch("stretched.gltf");
    write_file(path, slanted_triangle_gltf(false, R"([{"mesh": 0, "scale": [4, 1, 1]}])"));
    const MeshData mesh = load_gltf(path).parts.at(0).mesh;
    ASSERT_EQ(mesh.vertices.size(), 3u);
    const glm::vec3 want = glm::normalize(glm::vec3(0.25f, 1, 0));
    for (const Vertex& v : mesh.vertices) {
        EXPECT_LT(glm::length(v.normal - want), 1e-6f);
        EXPECT_NEAR(glm::dot(v.normal, v.position - mesh.vertices[0].position), 0, 1e-6f);
    }
}

// Normalised unsigned bytes and shorts span [0, 1]: their largest value, 255 or 65535, is 1.
// Bytes are read a 4-byte stride apart, as glTF aligns every vertex's element.
TEST(GltfLoader, NormalizedIntegerTexcoordsSpanZeroToOne) {
    const std::string data = bytes_of<float>({0, 0, 0, 1, 0, 0, 0, 1, 0}) +
                             bytes_of<uint8_t>({255, 0, 0, 0, 0, 255, 0, 0, 128, 64, 0, 0}) +
                             bytes_of<uint16_t>({65535, 0, 0, 65535, 32768, 16384});
    const std::string accessors =
        R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
            "min": [0, 0, 0], "max": [1, 1, 0]},
           {"bufferView": 1, "componentType": 5121, "normalized": true, "count": 3, "type": "VEC2"},
           {"bufferView": 2, "componentType": 5123, "normalized": true, "count": 3, "type": "VEC2"})";
    const std::string views = R"({"buffer": 0, "byteLength": 36},
        {"buffer": 0, "byteOffset": 36, "byteLength": 12, "byteStride": 4},
        {"buffer": 0, "byteOffset": 48, "byteLength": 12})";
    const glm::vec2 bytes[3] = {glm::vec2(1, 0), glm::vec2(0, 1), glm::vec2(128, 64) / 255.0f};
    const glm::vec2 shorts[3] = {glm::vec2(1, 0), glm::vec2(0, 1),
                                 glm::vec2(32768, 16384) / 65535.0f};
    for (const auto& [accessor, want] : {std::pair{"1", bytes}, std::pair{"2", shorts}}) {
        const fs::path path = scratch("normalized.gltf");
        write_file(path, mesh_gltf(data, R"("POSITION": 0, "TEXCOORD_0": )" + std::string(accessor),
                                   accessors, views));
        const MeshData mesh = load_gltf(path).parts.at(0).mesh;
        ASSERT_EQ(mesh.vertices.size(), 3u);
        for (size_t i = 0; i < 3; ++i) {
            EXPECT_FLOAT_EQ(mesh.vertices[i].uv.x, want[i].x)
                << "accessor " << accessor << ", " << i;
            EXPECT_FLOAT_EQ(mesh.vertices[i].uv.y, want[i].y)
                << "accessor " << accessor << ", " << i;
        }
    }
}

// A texture names its image, which need not be the image of its own index: texture 0 is image 1
// (blue) and texture 1 is image 0 (red).
TEST(GltfLoader, ATextureShowsTheImageItNames) {
    write_image(scratch("red.png"), 1, 1, {255, 0, 0, 255});
    write_image(scratch("blue.png"), 1, 1, {0, 0, 255, 255});
    const fs::path path = scratch("swapped.gltf");
    write_file(path, triangle_gltf(true, R"(, "material": 0)",
                                   R"(, "materials": [{"pbrMetallicRoughness":
                                          {"baseColorTexture": {"index": 0}},
                                       "occlusionTexture": {"index": 1}}],
                                      "textures": [{"source": 1}, {"source": 0}],
                                      "images": [{"uri": "red.png"}, {"uri": "blue.png"}])"));
    const ModelData model = load_gltf(path);
    ASSERT_EQ(model.materials.size(), 1u);
    ASSERT_EQ(model.materials[0].base_color_texture, 1);
    ASSERT_EQ(model.materials[0].occlusion_texture, 0);
    EXPECT_EQ(model.images.at(1)->rgba, (std::vector<uint8_t>{0, 0, 255, 255}));
    EXPECT_EQ(model.images.at(0)->rgba, (std::vector<uint8_t>{255, 0, 0, 255}));
}

// fitted_mesh centres the bounding box at the origin and makes half its diagonal the radius: a
// box from (0, 0, 0) to (2, 4, 6) has its centre at (1, 2, 3) and half a diagonal of
// sqrt(4 + 16 + 36) / 2 = sqrt(14).
TEST(FittedModel, TheBoxIsCentredAndScaledToTheRadius) {
    ModelData model;
    ModelPart part;
    for (const glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(2, 4, 0), glm::vec3(2, 4, 6)}) {
        Vertex v;
        v.position = p;
        part.mesh.vertices.push_back(v);
    }
    part.mesh.indices = {0, 1, 2};
    model.parts = {part};
    model.bounds_min = {0, 0, 0};
    model.bounds_max = {2, 4, 6};
    const MeshData fitted = fitted_mesh(model, 2.0f);
    ASSERT_EQ(fitted.vertices.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        const glm::vec3 want =
            (part.mesh.vertices[i].position - glm::vec3(1, 2, 3)) * (2.0f / std::sqrt(14.0f));
        EXPECT_LT(glm::length(fitted.vertices[i].position - want), 1e-6f) << i;
    }
}

// unit_sphere_view stands the eye where tan(fov_y / 2) = 1 / distance: a unit from the origin
// across the view lands on the frame's edge, the top of a wide frame or the right of a tall one.
TEST(FittedModel, TheUnitSphereViewPutsAUnitFromTheCentreOnTheFramesEdge) {
    OrbitCamera camera; // yaw 0, pitch 0: the eye on +z, looking down -z with +y up
    camera.target = {3, 4, 5};
    camera.distance = 10;
    const OrbitCamera view = unit_sphere_view(camera);
    EXPECT_EQ(view.looked_at(), glm::vec3(0));
    auto ndc = [&](float aspect, glm::vec3 p) {
        const glm::vec4 clip = view.projection(aspect) * view.view() * glm::vec4(p, 1);
        return glm::vec2(clip) / clip.w;
    };
    EXPECT_NEAR(ndc(2.0f, {0, 1, 0}).y, 1.0f, 1e-5f) << "wide";
    EXPECT_NEAR(ndc(0.5f, {1, 0, 0}).x, 1.0f, 1e-5f) << "tall";
}

// A node's scale changes a model's size, not the way its surfaces face: a model a millionth of a
// unit across, scaled by 1e-16 (its squared lengths and the node's determinant underflow a float)
// or by 1e14 (the determinant overflows it), has the file's normals and tangents, and the flat
// normals and tangents made when it has none, of the model unscaled; mirrored too (x scaled by
// -1e-16 is -1's mirror: the winding turns and the bitangent flips).
TEST(GltfLoader, ExtremeScalesKeepNormalsAndTangents) {
    MeshData torus = make_torus(0.7f, 0.3f, 12, 8);
    for (Vertex& v : torus.vertices)
        v.position *= 1e-6f; // scaled by 1e14, within the reach a model may have
    const fs::path path = scratch("scaled.gltf");
    save_gltf(path, torus, "torus");
    const std::string saved = read_file(path);
    auto load = [&](const std::string& x, const std::string& scale, const std::string& dropped) {
        std::string json = saved;
        const size_t node = json.find(R"("mesh": 0,)");
        EXPECT_NE(node, std::string::npos) << json;
        json.insert(node, R"("scale": [)" + x + scale + ", " + scale + ", " + scale + "], ");
        if (!dropped.empty()) {
            const size_t at = json.find(dropped);
            EXPECT_NE(at, std::string::npos) << dropped;
            json.erase(at, dropped.size());
        }
        write_file(path, json);
        return load_gltf(path).parts.at(0).mesh;
    };
    for (const char* x : {"", "-"})
        for (const char* dropped : {"", R"("TANGENT": 3,)", R"("NORMAL": 1,)"}) {
            const MeshData unscaled = load(x, "1", dropped);
            for (const char* scale : {"1e-16", "1e14"}) {
                const MeshData scaled = load(x, scale, dropped);
                ASSERT_EQ(scaled.vertices.size(), unscaled.vertices.size())
                    << x << scale << dropped;
                for (size_t i = 0; i < scaled.vertices.size(); ++i) {
                    const Vertex &got = scaled.vertices[i], &want = unscaled.vertices[i];
                    EXPECT_LT(glm::length(got.normal - want.normal), 1e-5f)
                        << "scale " << x << scale << ", without " << dropped << ": vertex " << i;
                    EXPECT_LT(glm::length(got.tangent - want.tangent), 1e-5f)
                        << "scale " << x << scale << ", without " << dropped << ": vertex " << i;
                }
            }
        }
}

// A material saved with its maps comes back with the same factors and pixels: as files beside a
// .gltf (with its buffer in a .bin), and as bytes inside a .glb.
TEST(GltfLoader, MaterialsRoundTripInBothForms) {
    fs::copy_file(kAssets / "textures" / "uv_checker.png", scratch("map_color.png"),
                  fs::copy_options::overwrite_existing);
    fs::copy_file(kAssets / "textures" / "tiles_ambient.png", scratch("map_occlusion.png"),
                  fs::copy_options::overwrite_existing);
    fs::copy_file(kAssets / "models" / "tiled_box_normal.png", scratch("map_normal.png"),
                  fs::copy_options::overwrite_existing);
    MaterialFiles files;
    files.factors.base_color = {0.5f, 0.25f, 1.0f, 1.0f};
    files.factors.metallic = 0.0f;
    files.factors.roughness = 0.75f;
    files.factors.occlusion_strength = 0.5f;
    files.factors.normal_scale = 0.35f; // written only with a normal map, as glTF holds it
    files.base_color = scratch("map_color.png");
    files.occlusion = scratch("map_occlusion.png");
    files.normal = scratch("map_normal.png");
    const ImageData color = read_image(files.base_color);
    const ImageData occlusion = read_image(files.occlusion);
    const ImageData normal = read_image(files.normal);
    for (const char* name : {"material.gltf", "material.glb"}) {
        const fs::path path = scratch(name);
        fs::remove(scratch("material.bin"));
        save_gltf(path, make_cube(1.0f), "cube", &files);
        EXPECT_EQ(fs::exists(scratch("material.bin")), path.extension() == ".gltf") << name;
        const ModelData model = load_gltf(path);
        EXPECT_TRUE(model.warnings.empty()) << name << ": " << model.warnings[0];
        ASSERT_EQ(model.materials.size(), 1u) << name;
        const MaterialData& m = model.materials[0];
        EXPECT_EQ(m.base_color, files.factors.base_color) << name;
        EXPECT_EQ(m.metallic, 0.0f) << name;
        EXPECT_EQ(m.roughness, 0.75f) << name;
        EXPECT_EQ(m.occlusion_strength, 0.5f) << name;
        EXPECT_EQ(m.normal_scale, 0.35f) << name;
        EXPECT_EQ(m.metallic_roughness_texture, -1) << name;
        ASSERT_GE(m.base_color_texture, 0) << name;
        ASSERT_GE(m.occlusion_texture, 0) << name;
        ASSERT_GE(m.normal_texture, 0) << name;
        EXPECT_EQ(model.images[size_t(m.base_color_texture)]->rgba, color.rgba) << name;
        EXPECT_EQ(model.images[size_t(m.occlusion_texture)]->rgba, occlusion.rgba) << name;
        EXPECT_EQ(model.images[size_t(m.normal_texture)]->rgba, normal.rgba) << name;
        EXPECT_EQ(model.parts.at(0).material, 0) << name;
    }
    // The .gltf refers to its maps by relative paths, so it moves with them.
    EXPECT_NE(read_file(scratch("material.gltf")).find(R"("uri": "map_color.png")"),
              std::string::npos);
}

TEST(GltfLoader, MissingAttributesAreMadeUpAndReported) {
    const fs::path path = scratch("bare.gltf");
    write_file(path, triangle_gltf(false));
    const ModelData model = load_gltf(path);
    ASSERT_EQ(model.parts.size(), 1u);
    const MeshData& mesh = model.parts[0].mesh;
    ASSERT_EQ(mesh.vertices.size(), 3u);
    for (const Vertex& v : mesh.vertices) // the triangle lies in z = 0, wound towards +Z
        EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
    auto warned = [&](const std::string& what) {
        for (const std::string& w : model.warnings)
            if (w.find(what) != std::string::npos)
                return true;
        return false;
    };
    EXPECT_TRUE(warned("no normals"));
    EXPECT_TRUE(warned("no texture coordinates"));

    // A second primitive lacking the same: the same warnings, each still said once.
    write_file(path, triangle_gltf(false, R"(}, {"attributes": {"POSITION": 0})"));
    const ModelData two = load_gltf(path);
    EXPECT_EQ(two.parts.size(), 2u);
    EXPECT_EQ(two.warnings, model.warnings);

    // Tangents without normals are left (they were made for normals the file does not have),
    // and the warning says so rather than that there were none.
    std::string tangents = triangle_gltf(true);
    for (
        const auto& [from, to] :
        {std::pair<std::string, std::string>{R"("TEXCOORD_0": 1)",
                                             R"("TEXCOORD_0": 1, "TANGENT": 2)"},
         {R"("type": "VEC2"})",
          R"("type": "VEC2"}, {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"})"},
         {R"("byteLength": 24})", R"("byteLength": 24}, {"buffer": 0, "byteLength": 60})"}}) {
        ASSERT_NE(tangents.find(from), std::string::npos) << from;
        tangents.replace(tangents.find(from), from.size(), to);
    }
    write_file(path, tangents);
    const ModelData ignored = load_gltf(path);
    EXPECT_NE(std::ranges::find(ignored.warnings, "a primitive has tangents but no normals: "
                                                  "tangents were generated for the flat normals"),
              ignored.warnings.end())
        << ignored.warnings.size();
}

TEST(GltfLoader, MissingTextureFallsBackToTheFactor) {
    const fs::path path = scratch("missing_texture.gltf");
    fs::remove(scratch("nowhere.png"));
    write_file(path, triangle_gltf(true, R"(, "material": 0)",
                                   R"(, "materials": [{"pbrMetallicRoughness":
                                          {"baseColorFactor": [0.5, 0.25, 1, 1],
                                           "baseColorTexture": {"index": 0}}}],
                                      "textures": [{"source": 0}],
                                      "images": [{"uri": "nowhere.png"}])"));
    const ModelData model = load_gltf(path);
    ASSERT_EQ(model.materials.size(), 1u);
    EXPECT_EQ(model.materials[0].base_color_texture, -1);
    EXPECT_EQ(model.materials[0].base_color, glm::vec4(0.5f, 0.25f, 1, 1));
    ASSERT_EQ(model.images.size(), 1u);
    EXPECT_FALSE(model.images[0].has_value());
    ASSERT_FALSE(model.warnings.empty());
    EXPECT_NE(model.warnings[0].find("nowhere.png"), std::string::npos) << model.warnings[0];
}

// The triangle with a base colour map read from `uri`.
std::string textured_triangle(const std::string& uri) {
    return triangle_gltf(true, R"(, "material": 0)",
                         R"(, "materials": [{"pbrMetallicRoughness":
                                {"baseColorTexture": {"index": 0}}}],
                            "textures": [{"source": 0}],
                            "images": [{"uri": ")" +
                             uri + R"("}])");
}

TEST(GltfLoader, EmbeddedAndExternalTexturesLoad) {
    const std::string png = read_file(kAssets / "textures" / "uv_checker.png");
    fs::copy_file(kAssets / "textures" / "uv_checker.png", scratch("checker.png"),
                  fs::copy_options::overwrite_existing);
    for (const std::string& uri :
         {std::string("checker.png"), "data:image/png;base64," + base64(png)}) {
        const fs::path path = scratch("textured.gltf");
        write_file(path, textured_triangle(uri));
        const ModelData model = load_gltf(path);
        ASSERT_EQ(model.images.size(), 1u);
        ASSERT_TRUE(model.images[0].has_value()) << uri.substr(0, 20);
        EXPECT_EQ(model.images[0]->width, 256u);
        EXPECT_EQ(model.materials[0].base_color_texture, 0);
        EXPECT_FALSE(model.parts[0].mesh.vertices[0].tangent == glm::vec4(0));
    }
    // An embedded image that does not decode is named as embedded, no file's name made up.
    const fs::path path = scratch("textured.gltf");
    write_file(path, textured_triangle("data:image/png;base64," + base64("not a png at all")));
    const std::string why = error_of([&] { load_gltf(path); });
    EXPECT_NE(why.find("textured.gltf: image 0: cannot read embedded image.png: "),
              std::string::npos)
        << why;
}

// A glTF whose counts, offsets and node graph are made to break a loader that trusts them: each
// is an error naming the problem, not a read past a buffer, a crash or a load without end.
TEST(GltfLoader, HostileFilesAreNamed) {
    const float data[18] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    auto gltf = [&](const std::string& accessors, const std::string& attributes,
                    const std::string& views = R"({"buffer": 0, "byteLength": 36},
                                                  {"buffer": 0, "byteOffset": 36, "byteLength": 36})",
                    const std::string& nodes = R"([{"mesh": 0}])", int buffer_length = 72) {
        const fs::path path = scratch("hostile.gltf");
        const std::string text = mesh_gltf({reinterpret_cast<const char*>(data), sizeof data},
                                           attributes, accessors, views, nodes);
        write_file(path,
                   replaced(text, R"("buffers": [{"byteLength": 72)",
                            R"("buffers": [{"byteLength": )" + std::to_string(buffer_length)));
        return error_of([&] { load_gltf(path); });
    };
    const std::string positions =
        R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"})";
    ASSERT_EQ(gltf(positions, R"("POSITION": 0)"), "") << "the file the others break";

    EXPECT_NE(gltf(positions + R"(, {"bufferView": 1, "componentType": 5126, "count": 1,
                                     "type": "VEC3"})",
                   R"("POSITION": 0, "NORMAL": 1)")
                  .find("NORMAL has 1 elements for 3 positions"),
              std::string::npos);
    EXPECT_NE(gltf(positions + R"(, {"bufferView": 1, "componentType": 5126, "count": 3,
                                     "type": "SCALAR"})",
                   R"("POSITION": 0, "COLOR_0": 1)")
                  .find("COLOR_0 has 1 components"),
              std::string::npos);
    // Sparse substitutions, which the loader does not apply: refused, not drawn without them.
    EXPECT_NE(gltf(R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "sparse": {"count": 1, "indices": {"bufferView": 1, "componentType": 5125},
                                  "values": {"bufferView": 1}}})",
                   R"("POSITION": 0)")
                  .find("accessor 0 is sparse, which the suite does not read"),
              std::string::npos);
    // A material index that is none.
    EXPECT_TRUE(gltf(positions, R"("POSITION": 0}, "material": -5, "extras": {)")
                    .ends_with("a primitive's material is -5, and the file has 0"));
    // A model of nothing but what the loader skips says what that was.
    EXPECT_TRUE(gltf(positions, R"("POSITION": 0}, "mode": 5, "extras": {)")
                    .ends_with("it has no triangles (a primitive of a triangle strip was "
                               "skipped: the suite draws triangle lists)"));
    // Offsets and counts whose products and sums wrap around 2^64.
    EXPECT_NE(gltf(R"({"bufferView": 0, "byteOffset": 18446744073709551580, "componentType": 5126,
                       "count": 3, "type": "VEC3"})",
                   R"("POSITION": 0)")
                  .find("accessor 0 reads past the end of its buffer view"),
              std::string::npos);
    EXPECT_NE(gltf(positions, R"("POSITION": 0)",
                   R"({"buffer": 0, "byteOffset": 18446744073709551580, "byteLength": 72})")
                  .find("buffer view 0 lies past the end of its buffer"),
              std::string::npos);
    EXPECT_NE(gltf(R"({"bufferView": 0, "componentType": 5126, "count": 6148914691236517206,
                       "type": "VEC3"})",
                   R"("POSITION": 0)")
                  .find("more than the 16777216 the suite reads"),
              std::string::npos);
    // Nothing to draw or to frame: a node that scales the mesh to a point, an accessor without
    // data (all zeros), a scale that overflows a float.
    EXPECT_NE(gltf(positions, R"("POSITION": 0)", R"({"buffer": 0, "byteLength": 36})",
                   R"([{"mesh": 0, "scale": [0, 0, 0]}])")
                  .find("none of its triangles has an area"),
              std::string::npos);
    EXPECT_NE(gltf(R"({"componentType": 5126, "count": 3, "type": "VEC3"})", R"("POSITION": 0)")
                  .find("none of its triangles has an area"),
              std::string::npos);
    EXPECT_EQ(gltf(positions, R"("POSITION": 0)", R"({"buffer": 0, "byteLength": 36})",
                   R"([{"mesh": 0, "scale": [1e-20, 1e-20, 1e-20]}])"),
              "")
        << "small, and not nothing";
    EXPECT_NE(gltf(positions, R"("POSITION": 0)", R"({"buffer": 0, "byteLength": 36})",
                   R"([{"mesh": 0, "scale": [1e39, 1, 1]}])")
                  .find("a position, once transformed, is not a finite number"),
              std::string::npos);
    // Finite, but too far out for the float arithmetic that frames and lights it (a bounding
    // box of diagonal infinity drew as background alone); a billion units out is not.
    for (const auto& [scale, said] :
         {std::pair{"1e30", "1e+30"}, std::pair{"3e38", "3e+38"}, std::pair{"-2e9", "2e+09"}})
        EXPECT_NE(gltf(positions, R"("POSITION": 0)", R"({"buffer": 0, "byteLength": 36})",
                       R"([{"mesh": 0, "scale": [1, )" + std::string(scale) + R"(, 1]}])")
                      .find("its positions reach " + std::string(said) +
                            " from the origin, more than the 1e+09 within which the suite can "
                            "frame and light a model"),
                  std::string::npos)
            << scale;
    EXPECT_EQ(gltf(positions, R"("POSITION": 0)", R"({"buffer": 0, "byteLength": 36})",
                   R"([{"mesh": 0, "scale": [1e9, 1e9, 1e9]}])"),
              "")
        << "large, and framed";
    // An embedded buffer shorter than its byteLength: named, not quoted (a model's buffer can
    // be megabytes of base64).
    const std::string short_buffer =
        gltf(positions, R"("POSITION": 0)", R"({"buffer": 0, "byteLength": 36})",
             R"([{"mesh": 0}])", 76);
    EXPECT_NE(short_buffer.find("an embedded data uri (96 characters of base64)"),
              std::string::npos)
        << short_buffer;
    EXPECT_EQ(short_buffer.find("base64,"), std::string::npos) << short_buffer;
    // Node 0 lists node 1 twice: two copies of the mesh, and a chain of such nodes would double
    // it at every level.
    EXPECT_NE(gltf(positions, R"("POSITION": 0)", R"({"buffer": 0, "byteLength": 36})",
                   R"([{"children": [1, 1]}, {"mesh": 0}])")
                  .find("node 1 is reached twice"),
              std::string::npos);

    const fs::path deep = scratch("deep.gltf");
    write_file(deep, R"({"asset": {"version": "2.0"}, "extras": )" + std::string(50000, '[') +
                         std::string(50000, ']') + "}");
    EXPECT_NE(error_of([&] { load_gltf(deep); }).find("its JSON nests deeper than 1000 levels"),
              std::string::npos);
}

// Each accessor within its limit, the model past its own: 2^22 positions without data and
// without normals make a part of 272 MiB (flat normals give every triangle its own vertices),
// and four such parts, as four primitives or as one mesh under four nodes, are more than the
// 1024 MiB a model may take. Refused from the counts, before a byte of them is allocated.
TEST(GltfLoader, AModelIsBoundedAsAWhole) {
    const std::string positions = R"({"componentType": 5126, "count": 4194304, "type": "VEC3"})";
    const std::string primitive = R"({"attributes": {"POSITION": 0}})";
    const std::string four_primitives = R"("scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [)" + primitive +
                                        "," + primitive + "," + primitive + "," + primitive + "]}]";
    const std::string four_nodes = R"("scenes": [{"nodes": [0, 1, 2, 3]}],
        "nodes": [{"mesh": 0}, {"mesh": 0}, {"mesh": 0}, {"mesh": 0}],
        "meshes": [{"primitives": [)" +
                                   primitive + "]}]";
    for (const std::string& scene : {four_primitives, four_nodes}) {
        const fs::path path = scratch("zeros.gltf");
        write_file(path, R"({"asset": {"version": "2.0"}, "scene": 0, "accessors": [)" + positions +
                             "], " + scene + "}");
        const std::string why = error_of([&] { load_gltf(path); });
        EXPECT_NE(why.find("zeros.gltf: its meshes would take more than 1024 MiB of vertices and "
                           "indices"),
                  std::string::npos)
            << scene << "\n"
            << why;
    }
}

// A buffer's data uri that does not decode is said in a few words, on one line: none of its
// text (which tinygltf quotes whole), not even what follows a character that is not base64.
TEST(GltfLoader, BadDataUrisAreSaidInAFewWords) {
    struct Case {
        std::string uri, why;
    };
    for (const Case& c :
         {Case{"data:application/octet-stream;base64,@@@@",
               "bad_uri.gltf: Failed to decode 'uri' : an embedded data uri (4 characters, not "
               "base64) in Buffer"},
          Case{"data:application/octet-stream;base64,AAAA@@@@\\nBB",
               "bad_uri.gltf: Failed to decode 'uri' : an embedded data uri (11 characters, not "
               "base64) in Buffer"},
          Case{"data:text/plain,hello@",
               "bad_uri.gltf: cannot read an embedded data uri (6 characters, not base64): the "
               "loader reads base64 ones, of application/octet-stream or "
               "application/gltf-buffer"}}) {
        std::string text = triangle_gltf(false);
        const size_t from = text.find("data:"), to = text.find('"', from);
        ASSERT_NE(to, std::string::npos);
        text.replace(from, to - from, c.uri);
        const fs::path path = scratch("bad_uri.gltf");
        write_file(path, text);
        const std::string why = error_of([&] { load_gltf(path); });
        EXPECT_NE(why.find(c.why), std::string::npos) << why;
        EXPECT_TRUE(why.ends_with(c.why)) << why;
        EXPECT_EQ(why.find('@'), std::string::npos) << why;
        EXPECT_EQ(why.find('\n'), std::string::npos) << why;
    }
}

TEST(GltfLoader, BadFilesAreNamed) {
    const fs::path missing = scratch("missing.glb");
    fs::remove(missing);
    EXPECT_NE(error_of([&] { load_gltf(missing); }).find("missing.glb: no such file"),
              std::string::npos);
    // A file named as a directory: what the system says, not "no such file".
    const fs::path through_a_file = kAssets / "meshes" / "sphere.glb" / "";
    EXPECT_NE(error_of([&] { load_gltf(through_a_file); }).find("sphere.glb/: Not a directory"),
              std::string::npos)
        << error_of([&] { load_gltf(through_a_file); });

    const fs::path truncated = scratch("truncated.glb");
    const std::string glb = read_file(kAssets / "meshes" / "sphere.glb");
    write_file(truncated, glb.substr(0, glb.size() / 2));
    std::string why = error_of([&] { load_gltf(truncated); });
    EXPECT_NE(why.find("truncated.glb"), std::string::npos) << why;

    const fs::path malformed = scratch("malformed.gltf");
    write_file(malformed, R"({"asset": {"version": "2.0"}, "meshes": [)");
    why = error_of([&] { load_gltf(malformed); });
    EXPECT_NE(why.find("malformed.gltf"), std::string::npos) << why;

    const fs::path no_bin = scratch("no_bin.gltf");
    fs::remove(scratch("absent.bin"));
    write_file(no_bin, R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 36,
                           "uri": "absent.bin"}]})");
    why = error_of([&] { load_gltf(no_bin); });
    EXPECT_NE(why.find("no_bin.gltf: cannot read absent.bin: no such file"), std::string::npos)
        << why;
    // A buffer without a uri: said once, and no file of no name.
    write_file(no_bin, R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 36}]})");
    why = error_of([&] { load_gltf(no_bin); });
    EXPECT_TRUE(why.ends_with("no_bin.gltf: 'uri' is missing from non binary glTF file buffer."))
        << why;
    // A buffer's file that is there but no file: what it is.
    for (const auto& [uri, what] : {std::pair{".", "it is a directory"},
                                    std::pair{"/dev/zero", "it is not a regular file"}}) {
        write_file(no_bin, R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 36,
                               "uri": ")" +
                               std::string(uri) + R"("}]})");
        why = error_of([&] { load_gltf(no_bin); });
        EXPECT_NE(why.find("no_bin.gltf: cannot read " + std::string(uri) + ": " + what),
                  std::string::npos)
            << why;
    }

    // An image given as a model: said in words, not with the JSON parser's dump of its bytes.
    const fs::path png = scratch("picture.gltf");
    fs::copy_file(kAssets / "textures" / "uv_checker.png", png,
                  fs::copy_options::overwrite_existing);
    why = error_of([&] { load_gltf(png); });
    EXPECT_NE(why.find("picture.gltf: not glTF: neither JSON nor a binary .glb"), std::string::npos)
        << why;
    EXPECT_TRUE(std::all_of(why.begin(), why.end(), [](char c) { return c >= 32 && c < 127; }))
        << why;

    // A file past tinygltf's 32-bit length is said so before it is read (a sparse file: no disk).
    const fs::path huge = scratch("huge.glb");
    write_file(huge, "glTF");
    fs::resize_file(huge, (uintmax_t(1) << 32) + 1);
    why = error_of([&] { load_gltf(huge); });
    fs::remove(huge);
    EXPECT_TRUE(why.ends_with("huge.glb: it is 4294967297 bytes, and tinygltf reads files of less "
                              "than 4 GiB"))
        << why;

    write_file(malformed, "{}");
    EXPECT_NE(error_of([&] {
                  load_gltf(malformed);
              }).find("malformed.gltf: not glTF: too short to hold a glTF document"),
              std::string::npos);

    const fs::path empty = scratch("empty.glb");
    write_file(empty, "");
    EXPECT_NE(error_of([&] { load_gltf(empty); }).find("empty"), std::string::npos);

    const fs::path draco = scratch("draco.gltf");
    write_file(draco,
               triangle_gltf(false, "", R"(, "extensionsUsed": ["KHR_draco_mesh_compression"],
                                        "extensionsRequired": ["KHR_draco_mesh_compression"])"));
    why = error_of([&] { load_gltf(draco); });
    EXPECT_NE(why.find("draco.gltf: it requires glTF extensions this loader does not support: "
                       "KHR_draco_mesh_compression"),
              std::string::npos)
        << why;

    // Indices past the end of their lists, and other versions of glTF.
    struct Invalid {
        std::string text, why;
    };
    const std::string materials = R"(, "materials": [{"pbrMetallicRoughness":
                                          {"baseColorTexture": {"index": 0}}}])";
    for (const Invalid& c :
         {Invalid{triangle_gltf(false, R"(, "material": 99)"),
                  "a primitive's material is 99, and the file has 0"},
          {triangle_gltf(true, R"(, "material": 0)", materials),
           "a material's texture is 0, and the file has 0"},
          {triangle_gltf(true, R"(, "material": 0)",
                         materials + R"(, "textures": [{"source": 99}])"),
           "texture 0's image is 99, and the file has 0"},
          {replaced(triangle_gltf(false), R"("scene": 0)", R"("scene": 7)"),
           "its scene is 7, and the file has 1"},
          {replaced(triangle_gltf(false), R"("version": "2.0")", R"("version": "3.0")"),
           "it is glTF 3.0; this loader reads glTF 2.0"},
          // Factors past glTF's 0..1, which the lighting they scale would follow out of range.
          {triangle_gltf(false, "", R"(, "materials": [{"pbrMetallicRoughness":
                                            {"roughnessFactor": 1e30}}])"),
           "material 0's roughnessFactor is 1e+30, outside glTF's 0..1"},
          {triangle_gltf(false, "", R"(, "materials": [{}, {"pbrMetallicRoughness":
                                            {"baseColorFactor": [1, -0.5, 1, 1]}}])"),
           "material 1's baseColorFactor[1] is -0.5, outside glTF's 0..1"},
          {triangle_gltf(false, "", R"(, "materials": [{"occlusionTexture":
                                            {"index": 0, "strength": 2}}])"),
           "material 0's occlusionTexture.strength is 2, outside glTF's 0..1"},
          {triangle_gltf(false, "", R"(, "materials": [{"normalTexture":
                                            {"index": 0, "scale": 1e39}}])"),
           "material 0's normalTexture.scale is 1e+39, not a finite float"}}) {
        const fs::path path = scratch("invalid.gltf");
        write_file(path, c.text);
        why = error_of([&] { load_gltf(path); });
        EXPECT_NE(why.find("invalid.gltf: " + c.why), std::string::npos) << why;
    }
    std::string glb1 = read_file(kAssets / "meshes" / "sphere.glb");
    glb1[4] = 1;
    write_file(scratch("version1.glb"), glb1);
    why = error_of([&] { load_gltf(scratch("version1.glb")); });
    EXPECT_NE(why.find("version1.glb: a binary glTF of version 1; this loader reads glTF 2.0"),
              std::string::npos)
        << why;

    // A link to itself: what the system says, not "no such file".
    const fs::path loop = scratch("loop.glb");
    fs::remove(loop);
    fs::create_symlink(loop.filename(), loop);
    why = error_of([&] { load_gltf(loop); });
    EXPECT_NE(why.find("loop.glb: Too many levels of symbolic links"), std::string::npos) << why;
    EXPECT_NE(error_of([&] { read_image(loop); }).find("Too many levels"), std::string::npos);
}

TEST(GltfLoader, UnreadableTextureIsReportedWithWhy) {
    // A uri is a URI reference: its percent escapes name the file "a directory.png" (and
    // tinygltf reads "a+directory.png" as that file too).
    const fs::path path = scratch("texture_dir.gltf");
    fs::create_directories(scratch("a directory.png"));
    for (const std::string uri : {"a%20directory.png", "a+directory.png"}) {
        write_file(path, textured_triangle(uri));
        const ModelData model = load_gltf(path);
        ASSERT_FALSE(model.warnings.empty());
        EXPECT_EQ(model.warnings[0], "texture " + uri +
                                         " cannot be read (it is a directory): its map is "
                                         "replaced by its material factor");
    }
}

// A model taken for its geometry alone (10's, 13's and 16's --model) loads whatever its images
// are: an image that is not one (a glTF file named as its image), one that is missing, one that
// decodes, none of them decoded or reported on.
TEST(GltfLoader, GeometryAloneLeavesTheImagesAside) {
    fs::copy_file(kAssets / "textures" / "uv_checker.png", scratch("checker.png"),
                  fs::copy_options::overwrite_existing);
    const fs::path path = scratch("geometry.gltf");
    for (const std::string uri : {"no-such-image.png", "checker.png", "geometry.gltf"}) {
        write_file(path, textured_triangle(uri));
        const ModelData model = load_gltf(path, false);
        EXPECT_TRUE(model.images.empty()) << uri;
        EXPECT_TRUE(std::ranges::none_of(model.warnings, [](const std::string& w) {
            return w.starts_with("texture");
        })) << uri;
        ASSERT_EQ(model.parts.size(), 1u) << uri;
        EXPECT_EQ(fitted_mesh(model).indices.size(), 3u) << uri;
    }
    EXPECT_NE(error_of([&] { load_gltf(path); }), "") << "the images decoded when asked for";
}

TEST(Tangents, GeneratedTangentsMatchTheGeneratorsOwn) {
    for (const MeshData& original : {make_sphere(1.0f, 16, 8), make_cube(1.0f), make_plane(1.0f, 2),
                                     make_torus(1, 0.3f, 16, 8)}) {
        MeshData mesh = original;
        generate_tangents(mesh);
        size_t compared = 0;
        for (size_t i = 0; i < mesh.vertices.size(); ++i) {
            const glm::vec3 n = original.vertices[i].normal;
            if (std::abs(n.y) > 0.99f && original.vertices.size() > 100)
                continue; // the sphere's poles: u is undefined there
            const glm::vec4 want = original.vertices[i].tangent, got = mesh.vertices[i].tangent;
            EXPECT_GT(glm::dot(glm::vec3(want), glm::vec3(got)), 0.95f) << i;
            EXPECT_EQ(want.w, got.w) << i;
            ++compared;
        }
        EXPECT_GT(compared, 4u);
    }
}

// A normal tilted against the UV gradient: the tangent is the gradient made perpendicular to the
// normal (Gram-Schmidt). With dP/du = (1, 0, 0) and N = (1, 0, 1) / sqrt(2), T = (1, 0, 0) -
// N (N . (1, 0, 0)) = (1/2, 0, -1/2), of unit length (1, 0, -1) / sqrt(2); cross(N, T) = (0, 1, 0)
// is dP/dv, down the image, so w = -1.
TEST(Tangents, AreMadePerpendicularToATiltedNormal) {
    MeshData mesh;
    const glm::vec2 uvs[3] = {{0, 0}, {1, 0}, {0, 1}};
    for (const glm::vec2 uv : uvs) {
        Vertex v;
        v.position = {uv, 0}; // dP/du = (1, 0, 0), dP/dv = (0, 1, 0)
        v.uv = uv;
        v.normal = glm::normalize(glm::vec3(1, 0, 1));
        mesh.vertices.push_back(v);
    }
    mesh.indices = {0, 1, 2};
    generate_tangents(mesh);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_LT(glm::length(glm::vec3(v.tangent) - glm::normalize(glm::vec3(1, 0, -1))), 1e-6f);
        EXPECT_EQ(v.tangent.w, -1.0f);
    }
}
