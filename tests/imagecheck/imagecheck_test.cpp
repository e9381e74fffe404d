#include "imagecheck.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <random>
#include <stdexcept>

using namespace lit::img;
namespace fs = std::filesystem;

namespace {

constexpr Rgba K{0, 0, 0, 255};
constexpr Rgba R{255, 0, 0, 255};
constexpr Rgba G{0, 255, 0, 255};
constexpr Rgba B{0, 0, 255, 255};
constexpr Rgba W{255, 255, 255, 255};

// 4x3 fixture, rows top to bottom:
//   K K R R
//   K G R R
//   B K K K
Image fixture() {
    return Image{4, 3, {K, K, R, R, K, G, R, R, B, K, K, K}};
}

// Renders a mask as rows of 0/1 so expectations read like pictures.
std::string bits(const std::vector<bool>& m, int w) {
    std::string s;
    for (size_t i = 0; i < m.size(); ++i) {
        s += m[i] ? '1' : '0';
        if ((i + 1) % w == 0 && i + 1 < m.size())
            s += '/';
    }
    return s;
}

std::vector<bool> parse_bits(const std::string& s) {
    std::vector<bool> m;
    for (char c : s)
        if (c != '/')
            m.push_back(c == '1');
    return m;
}

// Expects `fn` to throw E with `needle` in what().
template <class E, class F>
void expect_throw_containing(F fn, const std::string& needle) {
    try {
        fn();
        ADD_FAILURE() << "no exception thrown, expected one mentioning " << needle;
    } catch (const E& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
            << "message: " << e.what() << "\nmissing: " << needle;
    }
}

// Fresh directory per test so file tests cannot see each other's leftovers.
class TempDir : public ::testing::Test {
protected:
    fs::path dir;
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() / ("imagecheck_" + std::string(info->name()) + "_" +
                                           std::to_string(std::random_device{}()));
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    // Writes a PNG of 8- or 16-bit samples (`bits`), `channels` of them per pixel (grey, grey and
    // alpha, RGB), in layouts save never makes. Its own writer, so the fixtures do not come from
    // the library that reads them: unfiltered rows in stored (uncompressed) deflate blocks.
    void write_png(const fs::path& file, uint32_t w, uint32_t h, int channels, int bits,
                   const std::vector<uint16_t>& samples) {
        const uint8_t color_type[] = {0, 0, 4, 2, 6};
        std::vector<uint8_t> raw; // each row: filter type 0, then the samples, big-endian
        const size_t row = size_t(w) * channels;
        for (size_t y = 0; y < h; ++y) {
            raw.push_back(0);
            for (size_t i = 0; i < row; ++i) {
                const uint16_t v = samples.at(y * row + i);
                if (bits == 16)
                    raw.push_back(uint8_t(v >> 8));
                raw.push_back(uint8_t(v));
            }
        }
        std::vector<uint8_t> zlib{0x78, 0x01};
        for (size_t at = 0; at == 0 || at < raw.size(); at += 65535) {
            const size_t n = std::min<size_t>(65535, raw.size() - at);
            const bool last = at + n == raw.size();
            zlib.insert(zlib.end(), {uint8_t(last), uint8_t(n), uint8_t(n >> 8), uint8_t(~n),
                                     uint8_t(~n >> 8)});
            zlib.insert(zlib.end(), raw.begin() + at, raw.begin() + at + n);
        }
        uint32_t a = 1, b = 0; // Adler-32
        for (uint8_t c : raw)
            a = (a + c) % 65521, b = (b + a) % 65521;
        append_be(zlib, (b << 16) | a);

        std::vector<uint8_t> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
        std::vector<uint8_t> ihdr;
        append_be(ihdr, w);
        append_be(ihdr, h);
        ihdr.insert(ihdr.end(), {uint8_t(bits), color_type[channels], 0, 0, 0});
        append_chunk(png, "IHDR", ihdr);
        append_chunk(png, "IDAT", zlib);
        append_chunk(png, "IEND", {});
        std::ofstream(file, std::ios::binary)
            .write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    }

    static void append_be(std::vector<uint8_t>& out, uint32_t v) {
        out.insert(out.end(), {uint8_t(v >> 24), uint8_t(v >> 16), uint8_t(v >> 8), uint8_t(v)});
    }

    static void append_chunk(std::vector<uint8_t>& png, const char (&type)[5],
                             const std::vector<uint8_t>& data) {
        append_be(png, uint32_t(data.size()));
        const size_t start = png.size();
        png.insert(png.end(), type, type + 4);
        png.insert(png.end(), data.begin(), data.end());
        uint32_t crc = 0xffffffffu; // CRC-32 of type and data, bit by bit
        for (size_t i = start; i < png.size(); ++i) {
            crc ^= png[i];
            for (int k = 0; k < 8; ++k)
                crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
        }
        append_be(png, ~crc);
    }
};

} // namespace

TEST(ToString, FormatsAllFourChannels) {
    EXPECT_EQ(to_string(Rgba{12, 34, 56, 255}), "(12, 34, 56, 255)");
    EXPECT_EQ(to_string(Rgba{0, 0, 0, 0}), "(0, 0, 0, 0)");
}

TEST(ImageTest, AtIsRowMajorFromTop) {
    Image img = fixture();
    EXPECT_EQ(img.at(1, 1), G);
    EXPECT_EQ(img.at(0, 2), B);
    EXPECT_EQ(img.at(3, 0), R);
    img.at(3, 2) = W;
    EXPECT_EQ(img.pixels[2 * 4 + 3], W);
}

TEST(ImageTest, FilledAndEmpty) {
    EXPECT_TRUE(Image{}.empty());
    EXPECT_TRUE(Image::filled(2, 0, R).empty());
    const Image img = Image::filled(2, 3, R);
    EXPECT_FALSE(img.empty());
    ASSERT_EQ(img.pixels.size(), 6u);
    EXPECT_EQ(img.at(1, 2), R);
    EXPECT_THROW(Image::filled(-1, 2, R), std::invalid_argument);
}

TEST(Probe, ReadsInsideAndThrowsOutside) {
    const Image img = fixture();
    EXPECT_EQ(probe(img, 1, 1), G);
    EXPECT_EQ(probe(img, 3, 2), K);
    expect_throw_containing<std::out_of_range>([&] { probe(img, 4, 0); }, "(4, 0)");
    expect_throw_containing<std::out_of_range>([&] { probe(img, 0, 3); }, "(0, 3)");
    expect_throw_containing<std::out_of_range>([&] { probe(img, -1, 0); }, "(-1, 0)");
    expect_throw_containing<std::out_of_range>([&] { probe(img, 0, -1); }, "(0, -1)");
}

TEST(Histogram, CountsEveryColour) {
    const auto h = histogram(fixture());
    const std::map<Rgba, size_t> want{{K, 6}, {R, 4}, {G, 1}, {B, 1}};
    EXPECT_EQ(h, want);
}

TEST(Histogram, OverRect) {
    const Image img = fixture();
    EXPECT_EQ(histogram(img, Rect{2, 0, 2, 2}), (std::map<Rgba, size_t>{{R, 4}}));
    EXPECT_EQ(histogram(img, Rect{0, 1, 2, 2}), (std::map<Rgba, size_t>{{K, 2}, {G, 1}, {B, 1}}));
    EXPECT_TRUE(histogram(img, Rect{1, 1, 0, 0}).empty());
    EXPECT_THROW(histogram(img, Rect{3, 0, 2, 1}), std::out_of_range);
    EXPECT_THROW(histogram(img, Rect{-1, 0, 1, 1}), std::out_of_range);
}

TEST(DistinctColours, CountsUniqueRgba) {
    EXPECT_EQ(distinct_colours(fixture()), 4u);
    EXPECT_EQ(distinct_colours(Image::filled(3, 3, W)), 1u);
    Image img = Image::filled(2, 1, R);
    img.at(1, 0).a = 0; // alpha alone makes a colour distinct
    EXPECT_EQ(distinct_colours(img), 2u);
}

TEST(Coverage, FractionNotBackground) {
    EXPECT_DOUBLE_EQ(coverage(fixture(), K), 0.5);
    EXPECT_DOUBLE_EQ(coverage(fixture(), R), 8.0 / 12.0);
    EXPECT_DOUBLE_EQ(coverage(Image::filled(2, 2, W), W), 0.0);
    EXPECT_DOUBLE_EQ(coverage(Image{}, W), 0.0);
}

TEST(Brightest, CentroidOfThePlateau) {
    // A 2x2 plateau of the largest sum at columns 3-4, rows 1-2, a brighter single channel
    // elsewhere (255 in red alone sums lower) and a pixel one step below the plateau.
    Image image = Image::filled(8, 5, {10, 10, 10, 255});
    for (int y = 1; y <= 2; ++y)
        for (int x = 3; x <= 4; ++x)
            image.at(x, y) = {200, 200, 200, 255};
    image.at(0, 0) = {255, 0, 0, 255};
    image.at(7, 4) = {200, 200, 199, 255};
    const Brightest b = brightest(image);
    EXPECT_EQ(b.value, 600);
    EXPECT_EQ(b.count, 4u);
    EXPECT_FLOAT_EQ(b.x, 4.0f); // centres 3.5 and 4.5
    EXPECT_FLOAT_EQ(b.y, 2.0f); // centres 1.5 and 2.5
    EXPECT_EQ(brightest(Image{}).count, 0u);
}

TEST(RegionStatsTest, OverRect) {
    // K R R / G R R
    const RegionStats s = region_stats(fixture(), Rect{1, 0, 3, 2});
    EXPECT_EQ(s.count, 6u);
    EXPECT_DOUBLE_EQ(s.mean[0], 170.0);
    EXPECT_DOUBLE_EQ(s.mean[1], 42.5);
    EXPECT_DOUBLE_EQ(s.mean[2], 0.0);
    EXPECT_DOUBLE_EQ(s.mean[3], 255.0);
    EXPECT_DOUBLE_EQ(s.min[0], 0.0);
    EXPECT_DOUBLE_EQ(s.max[0], 255.0);
    EXPECT_DOUBLE_EQ(s.max[1], 255.0);
    EXPECT_DOUBLE_EQ(s.max[2], 0.0);
    EXPECT_DOUBLE_EQ(s.min[3], 255.0);
    EXPECT_THROW(region_stats(fixture(), Rect{0, 0, 5, 1}), std::out_of_range);
}

TEST(RegionStatsTest, GreyRampMeanMinMax) {
    Image img = Image::filled(4, 1, K);
    for (int x = 0; x < 4; ++x)
        img.at(x, 0) = {uint8_t(10 * x), uint8_t(100), uint8_t(250 - x), uint8_t(x)};
    const RegionStats s = region_stats(img, Rect{1, 0, 3, 1}); // x = 1..3
    EXPECT_DOUBLE_EQ(s.mean[0], 20.0);
    EXPECT_DOUBLE_EQ(s.min[0], 10.0);
    EXPECT_DOUBLE_EQ(s.max[0], 30.0);
    EXPECT_DOUBLE_EQ(s.mean[1], 100.0);
    EXPECT_DOUBLE_EQ(s.mean[2], 248.0);
    EXPECT_DOUBLE_EQ(s.min[2], 247.0);
    EXPECT_DOUBLE_EQ(s.max[2], 249.0);
    EXPECT_DOUBLE_EQ(s.mean[3], 2.0);
}

TEST(RegionStatsTest, OverMask) {
    const RegionStats s = region_stats(fixture(), [](int x, int) { return x == 0; }); // K K B
    EXPECT_EQ(s.count, 3u);
    EXPECT_DOUBLE_EQ(s.mean[2], 85.0);
    EXPECT_DOUBLE_EQ(s.min[2], 0.0);
    EXPECT_DOUBLE_EQ(s.max[2], 255.0);
    EXPECT_DOUBLE_EQ(s.mean[0], 0.0);

    EXPECT_EQ(region_stats(fixture(), Mask{}).count, 12u);

    const RegionStats none = region_stats(fixture(), [](int, int) { return false; });
    EXPECT_EQ(none.count, 0u);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(none.mean[i], 0.0);
        EXPECT_EQ(none.min[i], 0.0);
        EXPECT_EQ(none.max[i], 0.0);
    }
}

namespace {
// fixture() with errors 10 at (1,0), 7 at (2,1), 40 at (3,2), and an alpha-only change at (0,0).
Image perturbed() {
    Image img = fixture();
    img.at(0, 0).a = 0;
    img.at(1, 0) = {10, 0, 0, 255};
    img.at(2, 1) = {250, 7, 3, 255};
    img.at(3, 2) = {0, 0, 40, 255};
    return img;
}
} // namespace

TEST(Diff, IdenticalImages) {
    const DiffReport d = diff(fixture(), fixture(), 0);
    EXPECT_EQ(d.compared, 12u);
    EXPECT_EQ(d.over_tolerance, 0u);
    EXPECT_EQ(d.max_error, 0);
    EXPECT_DOUBLE_EQ(d.mean_error, 0.0);
    EXPECT_EQ(d.worst_x, -1);
    EXPECT_EQ(d.worst_y, -1);
    EXPECT_EQ(d.describe(), "compared 12 px, 0 over tolerance (0.00%), max error 0, mean error "
                            "0.000, no differing pixel");
}

TEST(Diff, MaxMeanWorst) {
    const DiffReport d = diff(perturbed(), fixture(), 7);
    EXPECT_EQ(d.compared, 12u);
    EXPECT_EQ(d.over_tolerance, 2u); // 10 and 40; 7 is not over 7
    EXPECT_EQ(d.max_error, 40);
    EXPECT_DOUBLE_EQ(d.mean_error, 57.0 / 12.0);
    EXPECT_EQ(d.worst_x, 3);
    EXPECT_EQ(d.worst_y, 2);
    EXPECT_EQ(d.worst_actual, (Rgba{0, 0, 40, 255}));
    EXPECT_EQ(d.worst_expected, K);
    EXPECT_EQ(d.describe(),
              "compared 12 px, 2 over tolerance (16.67%), max error 40, mean error 4.750, worst at "
              "(3, 2): actual (0, 0, 40, 255) vs expected (0, 0, 0, 255)");
}

TEST(Diff, ToleranceBoundaryIsInclusive) {
    EXPECT_EQ(diff(perturbed(), fixture(), 6).over_tolerance, 3u);
    EXPECT_EQ(diff(perturbed(), fixture(), 7).over_tolerance, 2u);
    EXPECT_EQ(diff(perturbed(), fixture(), 9).over_tolerance, 2u);
    EXPECT_EQ(diff(perturbed(), fixture(), 10).over_tolerance, 1u);
    EXPECT_EQ(diff(perturbed(), fixture(), 39).over_tolerance, 1u);
    EXPECT_EQ(diff(perturbed(), fixture(), 40).over_tolerance, 0u);
}

TEST(Diff, IgnoresAlpha) {
    Image a = fixture();
    for (Rgba& p : a.pixels)
        p.a = 7;
    const DiffReport d = diff(a, fixture(), 0);
    EXPECT_EQ(d.max_error, 0);
    EXPECT_EQ(d.over_tolerance, 0u);
}

TEST(Diff, FirstWorstPixelWinsTies) {
    Image a = perturbed();
    a.at(3, 0) = {255, 0, 40, 255}; // R -> error 40, earlier in scan order than (3, 2)
    const DiffReport d = diff(a, fixture(), 0);
    EXPECT_EQ(d.worst_x, 3);
    EXPECT_EQ(d.worst_y, 0);
}

TEST(Diff, MaskRestrictsComparedPixels) {
    const DiffReport d = diff(perturbed(), fixture(), 0, [](int x, int) { return x != 3; });
    EXPECT_EQ(d.compared, 9u);
    EXPECT_EQ(d.over_tolerance, 2u);
    EXPECT_EQ(d.max_error, 10);
    EXPECT_DOUBLE_EQ(d.mean_error, 17.0 / 9.0);
    EXPECT_EQ(d.worst_x, 1);
    EXPECT_EQ(d.worst_y, 0);
}

TEST(Diff, SizeMismatchThrows) {
    EXPECT_THROW(diff(Image::filled(4, 3, K), Image::filled(3, 4, K), 0), std::invalid_argument);
    EXPECT_THROW(diff(Image::filled(4, 3, K), Image{}, 0), std::invalid_argument);
}

TEST(Boundary, MarksBothSidesOfLabelChanges) {
    const std::vector<int> labels{1, 1, 2, 2, //
                                  1, 1, 2, 2, //
                                  3, 3, 3, 3};
    EXPECT_EQ(bits(boundary(labels, 4, 3), 4), "0110/1111/1111");
    EXPECT_EQ(bits(boundary(std::vector<int>(6, 5), 3, 2), 3), "000/000");
    EXPECT_THROW(boundary(labels, 4, 2), std::invalid_argument);
}

TEST(Dilate, SquareBrushClippedAtBorders) {
    const auto dot = parse_bits("00000/01000/00000/00000");
    EXPECT_EQ(bits(dilate(dot, 5, 4, 0), 5), "00000/01000/00000/00000");
    EXPECT_EQ(bits(dilate(dot, 5, 4, 1), 5), "11100/11100/11100/00000");
    EXPECT_EQ(bits(dilate(dot, 5, 4, 2), 5), "11110/11110/11110/11110");
    const auto corner = parse_bits("00000/00000/00000/00001");
    EXPECT_EQ(bits(dilate(corner, 5, 4, 1), 5), "00000/00000/00011/00011");
    EXPECT_EQ(bits(dilate(parse_bits("000/000"), 3, 2, 3), 3), "000/000");
    EXPECT_THROW(dilate(dot, 4, 4, 1), std::invalid_argument);
    EXPECT_THROW(dilate(dot, 5, 4, -1), std::invalid_argument);
}

TEST(EdgeMask, MarksColourChangesWithinRadius) {
    const Image img{6, 2, {K, K, K, W, W, W, K, K, K, W, W, W}};
    EXPECT_EQ(bits(edge_mask(img, 0), 6), "001100/001100");
    EXPECT_EQ(bits(edge_mask(img, 1), 6), "011110/011110");
    EXPECT_EQ(bits(edge_mask(Image::filled(3, 1, R), 2), 3), "000");
    // Alpha counts as a colour change too.
    Image a = Image::filled(3, 1, R);
    a.at(2, 0).a = 0;
    EXPECT_EQ(bits(edge_mask(a, 0), 3), "011");
}

TEST(Excluding, SelectsUnsetPixels) {
    const Mask m = excluding(parse_bits("10/01"), 2);
    EXPECT_FALSE(m(0, 0));
    EXPECT_TRUE(m(1, 0));
    EXPECT_TRUE(m(0, 1));
    EXPECT_FALSE(m(1, 1));
}

TEST(Excluding, DiffIgnoresShiftedSilhouette) {
    const Image expected{6, 1, {K, K, K, W, W, W}};
    const Image actual{6, 1, {K, K, W, W, W, W}}; // edge one pixel off
    EXPECT_EQ(diff(actual, expected, 0).over_tolerance, 1u);
    const DiffReport d = diff(actual, expected, 0, excluding(edge_mask(expected, 1), 6));
    EXPECT_EQ(d.compared, 2u);
    EXPECT_EQ(d.over_tolerance, 0u);
}

TEST_F(TempDir, PngRoundTripIsBitExact) {
    Image img = Image::filled(5, 3, K);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x)
            img.at(x, y) = {uint8_t(x * 50 + y), uint8_t(255 - x * 17 * y), uint8_t(x * y * 13),
                            uint8_t(y == 1 ? x * 60 : 255)}; // includes alpha 0 and partial alpha
    const fs::path file = dir / "round.png";
    save(img, file);
    const Image back = load(file);
    EXPECT_EQ(back.width, 5);
    EXPECT_EQ(back.height, 3);
    EXPECT_EQ(back.pixels, img.pixels);
}

TEST_F(TempDir, LoadExpandsGreyGreyAlphaRgbAnd16Bit) {
    write_png(dir / "grey.png", 2, 1, 1, 8, {0, 200});
    EXPECT_EQ(load(dir / "grey.png").pixels,
              (std::vector<Rgba>{{0, 0, 0, 255}, {200, 200, 200, 255}}));

    write_png(dir / "ga.png", 1, 1, 2, 8, {50, 128});
    EXPECT_EQ(load(dir / "ga.png").pixels, (std::vector<Rgba>{{50, 50, 50, 128}}));

    write_png(dir / "rgb.png", 1, 2, 3, 8, {1, 2, 3, 4, 5, 6});
    const Image rgb = load(dir / "rgb.png");
    EXPECT_EQ(rgb.width, 1);
    EXPECT_EQ(rgb.height, 2);
    EXPECT_EQ(rgb.at(0, 0), (Rgba{1, 2, 3, 255}));
    EXPECT_EQ(rgb.at(0, 1), (Rgba{4, 5, 6, 255}));

    write_png(dir / "deep.png", 1, 1, 3, 16, {65535, 0, 257 * 128});
    EXPECT_EQ(load(dir / "deep.png").at(0, 0), (Rgba{255, 0, 128, 255}));
}

TEST_F(TempDir, LoadMissingFileNamesIt) {
    const fs::path file = dir / "no_such_frame.png";
    expect_throw_containing<std::runtime_error>([&] { load(file); }, file.string());
}

TEST_F(TempDir, LoadZeroByteFileNamesIt) {
    const fs::path file = dir / "zero_bytes.png";
    std::ofstream(file).close();
    ASSERT_TRUE(fs::exists(file));
    ASSERT_EQ(fs::file_size(file), 0u);
    expect_throw_containing<std::runtime_error>([&] { load(file); }, file.string());
}

TEST_F(TempDir, SaveFailuresNameTheFile) {
    const fs::path bad = dir / "missing_dir" / "out.png";
    expect_throw_containing<std::runtime_error>([&] { save(fixture(), bad); }, bad.string());
    const fs::path empty = dir / "empty.png";
    expect_throw_containing<std::runtime_error>([&] { save(Image{}, empty); }, empty.string());
    EXPECT_FALSE(fs::exists(empty));
}
