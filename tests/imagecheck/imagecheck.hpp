// Image checks for comparing rendered frames against CPU-computed expectations.
#pragma once

#include <compare>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace lit::img {

struct Rgba {
    uint8_t r, g, b, a;
    auto operator<=>(const Rgba&) const = default;
};

// 8-bit RGBA image, row-major, row 0 = top of the picture (as stored in a PNG).
struct Image {
    int width = 0, height = 0;
    std::vector<Rgba> pixels;

    // Unchecked access for tight loops; use probe() when a bad coordinate should throw.
    Rgba at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
    Rgba& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
    bool empty() const { return width <= 0 || height <= 0; }
    // Builds a width x height image of one colour (synthetic tests, expected frames).
    static Image filled(int width, int height, Rgba colour);
};

// Axis-aligned pixel rectangle: columns [x, x+w), rows [y, y+h).
struct Rect {
    int x = 0, y = 0, w = 0, h = 0;
};

// Pixel selector: true = the pixel takes part (is compared / counted).
using Mask = std::function<bool(int x, int y)>;

// "(r, g, b, a)" for readable assertion messages.
std::string to_string(Rgba c);

// Reads an image file through the framework (lit::read_image): PPM and 8-bit PNG directly, any
// other format through OpenImageIO; grey becomes RGB, 16-bit and float become 8-bit.
// Throws std::runtime_error naming the file and the problem.
Image load(const std::filesystem::path& file);
// Writes RGBA8 pixels in the format the extension names; throws std::runtime_error naming
// the file and the problem.
void save(const Image& image, const std::filesystem::path& file);

// Bounds-checked pixel read; throws std::out_of_range naming the coordinates.
Rgba probe(const Image& image, int x, int y);

// Pixel count per colour, whole image or a rectangle (throws std::out_of_range if not inside).
std::map<Rgba, size_t> histogram(const Image& image);
std::map<Rgba, size_t> histogram(const Image& image, const Rect& rect);
// Number of distinct RGBA values: catches banding, noise or a blank frame at a glance.
size_t distinct_colours(const Image& image);

// Per-channel (r, g, b, a) statistics; all zero when count == 0.
struct RegionStats {
    double mean[4]{};
    double min[4]{};
    double max[4]{};
    size_t count = 0;
};
// Statistics over a rectangle (throws std::out_of_range if not inside the image).
RegionStats region_stats(const Image& image, const Rect& rect);
// Statistics over the pixels the mask selects (an empty mask selects all, as in diff).
RegionStats region_stats(const Image& image, const Mask& mask);

// Fraction of pixels (RGBA) different from the background: "did anything get drawn".
double coverage(const Image& image, Rgba background);

// The brightest pixels (largest r + g + b): that sum, how many pixels have it and the centroid
// of their centres. 8-bit values plateau at a peak, so the centroid, not the first maximum,
// locates a highlight.
struct Brightest {
    int value = -1;
    size_t count = 0;
    float x = 0, y = 0;
};
Brightest brightest(const Image& image);

struct DiffReport {
    size_t compared = 0, over_tolerance = 0;
    int max_error = 0;
    double mean_error = 0;
    int worst_x = -1, worst_y = -1; // first pixel with max_error; -1 when images match
    Rgba worst_actual{}, worst_expected{};
    // One line summary for a failure message.
    std::string describe() const;
};

// Compares RGB only (alpha ignored). A pixel's error is its largest per-channel absolute
// difference; it is over tolerance when error > tolerance. mean_error averages the pixel
// errors over the compared pixels. An empty mask compares everything. Throws
// std::invalid_argument on a size mismatch.
DiffReport diff(const Image& actual, const Image& expected, int tolerance, const Mask& mask = {});

// Marks pixels that have a 4-neighbour with a different label (both sides of each edge).
std::vector<bool> boundary(const std::vector<int>& labels, int w, int h);
// Grows a mask by radius pixels (Chebyshev distance, i.e. a square brush).
std::vector<bool> dilate(const std::vector<bool>& mask, int w, int h, int radius);
// Pixels within radius of a colour change: where rasterisation differences live.
std::vector<bool> edge_mask(const Image& image, int radius);
// Mask selecting the pixels NOT set in `excluded` (e.g. diff everything but the edges).
Mask excluding(std::vector<bool> excluded, int w);

} // namespace lit::img
