#include "imagecheck.hpp"

#include "image_io.hpp"

#include <cstring>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace lit::img {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void io_fail(const char* what, const fs::path& file, std::string why) {
    if (why.empty())
        why = "unknown error";
    throw std::runtime_error(std::string(what) + ": '" + file.string() + "': " + why);
}

bool inside(const Image& image, const Rect& r) {
    return r.x >= 0 && r.y >= 0 && r.w >= 0 && r.h >= 0 && r.x + r.w <= image.width &&
           r.y + r.h <= image.height;
}

void require_inside(const Image& image, const Rect& r) {
    if (!inside(image, r))
        throw std::out_of_range("rect (" + std::to_string(r.x) + ", " + std::to_string(r.y) + ", " +
                                std::to_string(r.w) + "x" + std::to_string(r.h) + ") outside " +
                                std::to_string(image.width) + "x" + std::to_string(image.height) +
                                " image");
}

void require_size(size_t size, int w, int h, const char* what) {
    if (w < 0 || h < 0 || size != static_cast<size_t>(w) * static_cast<size_t>(h))
        throw std::invalid_argument(std::string(what) + ": size " + std::to_string(size) +
                                    " does not match " + std::to_string(w) + "x" +
                                    std::to_string(h));
}

// Single accumulator so the rect and mask variants cannot drift apart.
struct StatsAccumulator {
    RegionStats stats;
    double sum[4]{};

    void add(Rgba c) {
        const double v[4] = {double(c.r), double(c.g), double(c.b), double(c.a)};
        for (int i = 0; i < 4; ++i) {
            stats.min[i] = stats.count ? std::min(stats.min[i], v[i]) : v[i];
            stats.max[i] = stats.count ? std::max(stats.max[i], v[i]) : v[i];
            sum[i] += v[i];
        }
        ++stats.count;
    }
    RegionStats finish() {
        for (int i = 0; i < 4 && stats.count; ++i)
            stats.mean[i] = sum[i] / double(stats.count);
        return stats;
    }
};

} // namespace

Image Image::filled(int width, int height, Rgba colour) {
    if (width < 0 || height < 0)
        throw std::invalid_argument("Image::filled: negative size");
    return Image{
        width, height,
        std::vector<Rgba>(static_cast<size_t>(width) * static_cast<size_t>(height), colour)};
}

std::string to_string(Rgba c) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "(%d, %d, %d, %d)", c.r, c.g, c.b, c.a);
    return buf;
}

Image load(const fs::path& file) {
    lit::ImageData data;
    try {
        data = lit::read_image(file);
    } catch (const std::exception& e) {
        io_fail("load", file, e.what());
    }
    Image image = Image::filled(int(data.width), int(data.height), {0, 0, 0, 255});
    static_assert(sizeof(Rgba) == 4);
    std::memcpy(image.pixels.data(), data.rgba.data(), data.rgba.size());
    return image;
}

void save(const Image& image, const fs::path& file) {
    if (image.empty())
        io_fail("save", file, "empty image");
    require_size(image.pixels.size(), image.width, image.height, "save");
    std::vector<uint8_t> rgba(image.pixels.size() * 4);
    std::memcpy(rgba.data(), image.pixels.data(), rgba.size());
    try {
        lit::write_image(file, uint32_t(image.width), uint32_t(image.height), rgba);
    } catch (const std::exception& e) {
        io_fail("save", file, e.what());
    }
}

Rgba probe(const Image& image, int x, int y) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height)
        throw std::out_of_range("probe (" + std::to_string(x) + ", " + std::to_string(y) +
                                ") outside " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " image");
    return image.at(x, y);
}

std::map<Rgba, size_t> histogram(const Image& image) {
    return histogram(image, Rect{0, 0, image.width, image.height});
}

std::map<Rgba, size_t> histogram(const Image& image, const Rect& rect) {
    require_inside(image, rect);
    std::map<Rgba, size_t> counts;
    for (int y = rect.y; y < rect.y + rect.h; ++y)
        for (int x = rect.x; x < rect.x + rect.w; ++x)
            ++counts[image.at(x, y)];
    return counts;
}

size_t distinct_colours(const Image& image) {
    return histogram(image).size();
}

RegionStats region_stats(const Image& image, const Rect& rect) {
    require_inside(image, rect);
    StatsAccumulator acc;
    for (int y = rect.y; y < rect.y + rect.h; ++y)
        for (int x = rect.x; x < rect.x + rect.w; ++x)
            acc.add(image.at(x, y));
    return acc.finish();
}

RegionStats region_stats(const Image& image, const Mask& mask) {
    StatsAccumulator acc;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (!mask || mask(x, y))
                acc.add(image.at(x, y));
    return acc.finish();
}

double coverage(const Image& image, Rgba background) {
    if (image.pixels.empty())
        return 0.0;
    const auto drawn = std::count_if(image.pixels.begin(), image.pixels.end(),
                                     [&](Rgba c) { return c != background; });
    return double(drawn) / double(image.pixels.size());
}

Brightest brightest(const Image& image) {
    Brightest out;
    double sx = 0, sy = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const Rgba c = image.at(x, y);
            const int b = c.r + c.g + c.b;
            if (b > out.value)
                out.value = b, out.count = 0, sx = sy = 0;
            if (b == out.value)
                sx += x + 0.5, sy += y + 0.5, ++out.count;
        }
    if (out.count > 0)
        out.x = float(sx / double(out.count)), out.y = float(sy / double(out.count));
    return out;
}

std::string DiffReport::describe() const {
    const double pct = compared ? 100.0 * double(over_tolerance) / double(compared) : 0.0;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "compared %zu px, %zu over tolerance (%.2f%%), max error %d, mean error %.3f",
                  compared, over_tolerance, pct, max_error, mean_error);
    std::string s = buf;
    if (worst_x < 0)
        return s + ", no differing pixel";
    return s + ", worst at (" + std::to_string(worst_x) + ", " + std::to_string(worst_y) +
           "): actual " + to_string(worst_actual) + " vs expected " + to_string(worst_expected);
}

DiffReport diff(const Image& actual, const Image& expected, int tolerance, const Mask& mask) {
    if (actual.width != expected.width || actual.height != expected.height)
        throw std::invalid_argument("diff: size mismatch, actual " + std::to_string(actual.width) +
                                    "x" + std::to_string(actual.height) + " vs expected " +
                                    std::to_string(expected.width) + "x" +
                                    std::to_string(expected.height));
    DiffReport rep;
    double sum = 0;
    for (int y = 0; y < actual.height; ++y) {
        for (int x = 0; x < actual.width; ++x) {
            if (mask && !mask(x, y))
                continue;
            const Rgba a = actual.at(x, y), e = expected.at(x, y);
            const int err =
                std::max({std::abs(a.r - e.r), std::abs(a.g - e.g), std::abs(a.b - e.b)});
            ++rep.compared;
            sum += err;
            rep.over_tolerance += err > tolerance;
            if (err > rep.max_error) { // strict: keeps the first worst pixel in scan order
                rep.max_error = err;
                rep.worst_x = x;
                rep.worst_y = y;
                rep.worst_actual = a;
                rep.worst_expected = e;
            }
        }
    }
    rep.mean_error = rep.compared ? sum / double(rep.compared) : 0.0;
    return rep;
}

std::vector<bool> boundary(const std::vector<int>& labels, int w, int h) {
    require_size(labels.size(), w, h, "boundary");
    std::vector<bool> out(labels.size(), false);
    const auto L = [&](int x, int y) { return labels[static_cast<size_t>(y) * w + x]; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int c = L(x, y);
            out[static_cast<size_t>(y) * w + x] =
                (x > 0 && L(x - 1, y) != c) || (x + 1 < w && L(x + 1, y) != c) ||
                (y > 0 && L(x, y - 1) != c) || (y + 1 < h && L(x, y + 1) != c);
        }
    return out;
}

std::vector<bool> dilate(const std::vector<bool>& mask, int w, int h, int radius) {
    require_size(mask.size(), w, h, "dilate");
    if (radius < 0)
        throw std::invalid_argument("dilate: negative radius");
    // A Chebyshev ball is a square, so a row pass followed by a column pass is exact.
    std::vector<bool> rows(mask.size(), false), out(mask.size(), false);
    const auto idx = [w](int x, int y) { return static_cast<size_t>(y) * w + x; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = std::max(0, x - radius); k <= std::min(w - 1, x + radius); ++k)
                if (mask[idx(k, y)]) {
                    rows[idx(x, y)] = true;
                    break;
                }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = std::max(0, y - radius); k <= std::min(h - 1, y + radius); ++k)
                if (rows[idx(x, k)]) {
                    out[idx(x, y)] = true;
                    break;
                }
    return out;
}

std::vector<bool> edge_mask(const Image& image, int radius) {
    require_size(image.pixels.size(), image.width, image.height, "edge_mask");
    std::vector<int> labels(image.pixels.size());
    std::transform(image.pixels.begin(), image.pixels.end(), labels.begin(), [](Rgba c) {
        return static_cast<int>(uint32_t(c.r) | uint32_t(c.g) << 8 | uint32_t(c.b) << 16 |
                                uint32_t(c.a) << 24);
    });
    return dilate(boundary(labels, image.width, image.height), image.width, image.height, radius);
}

Mask excluding(std::vector<bool> excluded, int w) {
    return [excluded = std::move(excluded), w](int x, int y) {
        return !excluded[static_cast<size_t>(y) * w + x];
    };
}

} // namespace lit::img
