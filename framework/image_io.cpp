#include "image_io.hpp"

#include "oiio_module.h"
#include "paths.hpp"
#include "vk.hpp"

#include <cctype>
#include <charconv>
#include <climits>
#include <cstdio>
#include <cstring>
#include <dlfcn.h>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <random>
#include <stb_image.h>
#include <unistd.h>
#include <zlib.h>

namespace lit {

namespace fs = std::filesystem;

namespace {

// What note_input recorded, once guard_inputs() was called.
std::mutex g_inputs_mutex;
bool g_guarding = false;
std::vector<fs::path> g_inputs;

// OpenImageIO, loaded on first use (see oiio_module.cpp for why it is a module).
struct Oiio {
    decltype(&lit_oiio_read) read;
    decltype(&lit_oiio_can_write) can_write;
    decltype(&lit_oiio_encode) encode;
    decltype(&lit_oiio_free) free;
};

const Oiio& oiio() {
    static Oiio api{};
    static std::string failure;
    static std::once_flag once;
    std::call_once(once, [] {
        const fs::path path = module_dir() / "liblit_oiio.so";
        void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL); // stays loaded until exit
        if (!module) {
            failure = "cannot load image support: " + std::string(dlerror());
            return;
        }
        api.read = reinterpret_cast<decltype(api.read)>(dlsym(module, "lit_oiio_read"));
        api.can_write =
            reinterpret_cast<decltype(api.can_write)>(dlsym(module, "lit_oiio_can_write"));
        api.encode = reinterpret_cast<decltype(api.encode)>(dlsym(module, "lit_oiio_encode"));
        api.free = reinterpret_cast<decltype(api.free)>(dlsym(module, "lit_oiio_free"));
        if (!api.read || !api.can_write || !api.encode || !api.free)
            failure = "cannot load image support: " + path.string() + " is incomplete";
    });
    if (!failure.empty())
        throw Error(failure);
    return api;
}

// Binary PPM (P6) is read and written here without OpenImageIO: it is how the test harness
// exchanges frames with the samples, fast.
bool is_ppm(const fs::path& path) {
    return path.extension() == ".ppm";
}

// PNG, what a sample writes by default, is written here: loading OpenImageIO took half a second
// of every run that saved a frame.
bool is_png(const fs::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".png";
}

std::vector<uint8_t> ppm_bytes(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba) {
    const std::string header =
        "P6\n" + std::to_string(width) + ' ' + std::to_string(height) + "\n255\n";
    std::vector<uint8_t> ppm(header.begin(), header.end());
    ppm.resize(header.size() + size_t(width) * height * 3);
    for (size_t i = 0, n = size_t(width) * height; i < n; ++i)
        std::memcpy(&ppm[header.size() + i * 3], &rgba[i * 4], 3);
    return ppm;
}

void append_be32(std::vector<uint8_t>& out, uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8)
        out.push_back(uint8_t(v >> shift));
}

// 8-bit RGBA PNG, deflated by zlib. Every row takes the Sub filter (each byte less the byte of
// the pixel to its left), which turns a frame's flat background and smooth shading into runs of
// small numbers, and zlib's level 3: on two 800x600 frames of the suite, 13 and 27 ms against
// stb_image_write's 70 and 98 ms, and files a quarter smaller.
std::vector<uint8_t> png_bytes(const fs::path& path, uint32_t width, uint32_t height,
                               const std::vector<uint8_t>& rgba) {
    const size_t stride = size_t(width) * 4;
    std::vector<uint8_t> rows((stride + 1) * height);
    for (size_t y = 0; y < height; ++y) {
        const uint8_t* in = &rgba[y * stride];
        uint8_t* out = &rows[y * (stride + 1)];
        out[0] = 1; // the Sub filter
        std::memcpy(out + 1, in, std::min<size_t>(4, stride));
        for (size_t x = 4; x < stride; ++x)
            out[1 + x] = uint8_t(in[x] - in[x - 4]);
    }
    uLongf deflated = compressBound(uLong(rows.size()));
    std::vector<uint8_t> idat(deflated);
    if (compress2(idat.data(), &deflated, rows.data(), uLong(rows.size()), 3) != Z_OK)
        throw Error("cannot write " + path.string() + ": PNG encoding failed");
    idat.resize(deflated);

    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    auto chunk = [&](const char* type, std::span<const uint8_t> data) {
        append_be32(png, uint32_t(data.size()));
        const size_t start = png.size();
        png.insert(png.end(), type, type + 4);
        png.insert(png.end(), data.begin(), data.end());
        append_be32(png, uint32_t(crc32(0, &png[start], uInt(png.size() - start)))); // type, data
    };
    // Width, height, 8 bits per sample, colour type 6 (RGBA), deflate, filters, no interlace.
    std::vector<uint8_t> header;
    append_be32(header, width);
    append_be32(header, height);
    header.insert(header.end(), {8, 6, 0, 0, 0});
    chunk("IHDR", header);
    chunk("IDAT", idat);
    chunk("IEND", {});
    return png;
}

// Before decoding: see LIT_MAX_IMAGE_SIDE.
void check_side(const std::string& what, uint64_t width, uint64_t height) {
    if (const std::string why = lit_image_size_problem(width, height); !why.empty())
        throw Error("cannot read " + what + ": " + why);
}

// The PPM the suite writes (binary, 8-bit, no comments); nullopt for any other, which
// OpenImageIO reads (ASCII, 16-bit, a header with comments).
std::optional<ImageData> read_ppm(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string magic, w, h, maxval;
    in >> magic >> w >> h >> maxval;
    in.get(); // the one whitespace byte before the pixels
    uint32_t width = 0, height = 0;
    const auto parse = [](const std::string& text, uint32_t& value) {
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        return ec == std::errc() && end == text.data() + text.size();
    };
    if (!in || magic != "P6" || maxval != "255" || !parse(w, width) || !parse(h, height))
        return std::nullopt;
    if (width == 0 || height == 0)
        throw Error("cannot read " + path.string() + ": it has no pixels");
    check_side(path.string(), width, height);
    std::vector<char> rgb(size_t(width) * height * 3);
    if (!in.read(rgb.data(), std::streamsize(rgb.size())))
        throw Error("cannot read " + path.string() + ": the file is truncated");
    ImageData out{width, height, std::vector<uint8_t>(size_t(width) * height * 4, 255)};
    for (size_t i = 0, n = size_t(width) * height; i < n; ++i)
        std::memcpy(&out.rgba[i * 4], &rgb[i * 3], 3);
    return out;
}

// 8-bit PNG, the format of the suite's textures, is decoded here with stb_image: loading
// OpenImageIO costs a second of start-up on a loaded machine, ten times what the decode does.
// stb_image returns 8-bit PNG samples exactly as they are stored, as OpenImageIO does. Other
// bit depths go to OpenImageIO. A PNG cut short, and a damaged 8-bit one, are refused here:
// OpenImageIO's PNG reader loses a string to libpng's longjmp on such a file (LeakSanitizer
// reports it).
std::optional<ImageData> decode_png8(std::span<const uint8_t> bytes, const std::string& what) {
    static constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0)
        return std::nullopt;
    auto be32 = [&](size_t at) {
        return uint32_t(bytes[at]) << 24 | uint32_t(bytes[at + 1]) << 16 |
               uint32_t(bytes[at + 2]) << 8 | uint32_t(bytes[at + 3]);
    };
    // The IHDR chunk comes first: its width and height, big-endian, at bytes 16 and 20, and its
    // bit depth at byte 24. A size past the limit is refused from them, before any data is read.
    if (bytes.size() >= 33)
        check_side(what, be32(16), be32(20));
    // Its chunks (length, type, data, checksum) must run to IEND, whatever its bit depth: a file
    // cut short is said to be so here, where stb_image's reason can be a cut chunk's type.
    for (uint64_t at = 8;; at += 12 + uint64_t(be32(size_t(at)))) {
        if (at + 12 > bytes.size() || at + 12 + be32(size_t(at)) > bytes.size())
            throw Error("cannot read " + what + ": the PNG data is cut short");
        if (std::memcmp(&bytes[size_t(at) + 4], "IEND", 4) == 0)
            break;
    }
    if (bytes.size() < 33 || bytes[24] != 8) // no IHDR first: OpenImageIO says what is wrong
        return std::nullopt;
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels =
        stbi_load_from_memory(bytes.data(), int(bytes.size()), &width, &height, &channels, 4);
    if (!pixels) {
        const char* said = stbi_failure_reason();
        throw Error("cannot read " + what + ": the PNG data is damaged" +
                    (said && *said ? std::string(" (") + said + ")" : ""));
    }
    ImageData out{uint32_t(width), uint32_t(height),
                  std::vector<uint8_t>(pixels, pixels + size_t(width) * size_t(height) * 4)};
    stbi_image_free(pixels);
    return out;
}

ImageData take(const LitPixels& pixels) {
    ImageData out{pixels.width, pixels.height, {}};
    out.rgba.assign(pixels.rgba, pixels.rgba + size_t(pixels.width) * pixels.height * 4);
    oiio().free(pixels.rgba);
    return out;
}

} // namespace

void guard_inputs() {
    const std::lock_guard lock(g_inputs_mutex);
    g_guarding = true;
}

void note_input(const fs::path& path) {
    const std::lock_guard lock(g_inputs_mutex);
    if (g_guarding)
        g_inputs.push_back(path);
}

ImageData read_image(const fs::path& path) {
    note_input(path);
    const std::string what = path.string();
    if (const std::optional<std::string> why = why_unreadable(path))
        throw Error("cannot read " + what + ": " + *why);
    if (is_ppm(path))
        if (std::optional<ImageData> ppm = read_ppm(path))
            return std::move(*ppm);
    if (is_png(path)) {
        std::ifstream in(path, std::ios::binary);
        const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
        if (std::optional<ImageData> png = decode_png8(bytes, what))
            return std::move(*png);
    }
    LitPixels pixels{};
    char err[512];
    if (oiio().read(what.c_str(), nullptr, 0, &pixels, err, sizeof err))
        throw Error("cannot read " + what + ": " + err);
    return take(pixels);
}

ImageData decode_image(std::span<const uint8_t> bytes, const std::string& name) {
    if (bytes.empty())
        throw Error("cannot read " + name + ": no data");
    if (std::optional<ImageData> png = decode_png8(bytes, name))
        return std::move(*png);
    LitPixels pixels{};
    char err[512];
    if (oiio().read(name.c_str(), bytes.data(), bytes.size(), &pixels, err, sizeof err))
        throw Error("cannot read " + name + ": " + err);
    return take(pixels);
}

// The image replaces the file a link names, as a shell's redirection would write into it, and
// not the link. 40 links, as the kernel follows, before the chain is taken to loop.
fs::path through_links(fs::path path) {
    const fs::path given = path;
    std::error_code ec;
    for (int hops = 0; fs::is_symlink(path, ec); ++hops) {
        if (hops == 40)
            throw Error("cannot write " + given.string() + ": " + std::strerror(ELOOP));
        const fs::path to = fs::read_symlink(path, ec);
        if (ec)
            break;
        path = to.is_absolute() ? to : path.parent_path() / to;
    }
    return path;
}

namespace {

// check_writable, but for what only writing finds out.
void check_place(const fs::path& path, uint32_t width, uint32_t height) {
    const fs::path target = through_links(path);
    const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::error_code ec;
    {
        const std::lock_guard lock(g_inputs_mutex);
        for (const fs::path& input : g_inputs)
            if (fs::equivalent(target, input, ec))
                throw Error("cannot write " + path.string() + ": " +
                            (input == path ? std::string("the run read it")
                                           : "it is " + input.string() + ", which the run read") +
                            " as an input");
    }
    if (fs::is_directory(target, ec))
        throw Error("cannot write " + path.string() + ": it is a directory");
    // A device or a named pipe would be replaced by a file of that name.
    if (fs::exists(target, ec) && !fs::is_regular_file(target, ec))
        throw Error("cannot write " + path.string() + ": it is not a regular file");
    if (target.filename().string().size() > NAME_MAX)
        throw Error("cannot write " + path.string() + ": " + std::strerror(ENAMETOOLONG));
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
        throw Error("cannot write " + path.string() + ": " + dir.string() + " is not a directory");
    if (!fs::is_directory(dir, ec))
        throw Error("cannot write " + path.string() + ": directory " + dir.string() +
                    " does not exist");
    if (access(dir.c_str(), W_OK) != 0)
        throw Error("cannot write " + path.string() + ": directory " + dir.string() +
                    " is not writable");
    // OpenImageIO's PNM writer puts the colour frame under either name, as P6 (a .ppm).
    const fs::path ext = path.extension();
    if (ext == ".pgm" || ext == ".pbm")
        throw Error("cannot write " + path.string() + ": " + ext.string() +
                    " holds grey levels, and the image is in colour: write .ppm");
    char err[512];
    if (!is_ppm(path) && !is_png(path) &&
        oiio().can_write(path.c_str(), width, height, err, sizeof err))
        throw Error("cannot write " + path.string() + ": " + err);
}

// A file beside `path` for the image to be written into and then renamed: created here, and
// only if nothing is there yet under its random name, so a link someone left at a name they could
// guess cannot send the image into another file.
fs::path make_partial(const fs::path& path) {
    std::random_device random;
    // Named after the file, unless that would make its name longer than a name can be.
    std::string name = "." + path.filename().string();
    if (name.size() + std::string_view(".01234567.partial").size() > NAME_MAX)
        name.clear();
    for (int attempt = 0; attempt < 100; ++attempt) {
        char suffix[16];
        std::snprintf(suffix, sizeof suffix, ".%08x", unsigned(random()));
        const fs::path temp = path.parent_path() / (name + suffix + ".partial");
        const int fd =
            open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666); // EXCL: not a link
        if (fd >= 0) {
            close(fd);
            return temp;
        }
        if (errno != EEXIST)
            throw Error("cannot write " + path.string() + ": " + std::strerror(errno));
    }
    throw Error("cannot write " + path.string() + ": no free name for its partial file");
}

// The image in the format `path`'s extension names; throws Error naming `path`.
std::vector<uint8_t> encode(const fs::path& path, uint32_t width, uint32_t height,
                            const std::vector<uint8_t>& rgba) {
    if (is_ppm(path))
        return ppm_bytes(width, height, rgba);
    if (is_png(path))
        return png_bytes(path, width, height, rgba);
    uint8_t* bytes = nullptr;
    size_t size = 0;
    char err[512];
    if (oiio().encode(path.c_str(), width, height, rgba.data(), &bytes, &size, err, sizeof err))
        throw Error("cannot write " + path.string() + ": " + err);
    std::vector<uint8_t> encoded(bytes, bytes + size);
    oiio().free(bytes);
    // A writer that reports success and writes nothing wrote no image.
    if (encoded.empty())
        throw Error("cannot write " + path.string() + ": its writer wrote nothing");
    return encoded;
}

// Writes `bytes` as the whole of `file`; returns 0, or the errno of what failed (a full disk).
int write_file(const fs::path& file, const std::vector<uint8_t>& bytes) {
    std::FILE* f = std::fopen(file.c_str(), "wb");
    if (!f)
        return errno;
    // What fwrite leaves buffered fails at fclose.
    int error = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() ? 0 : errno;
    if (std::fclose(f) != 0 && error == 0)
        error = errno;
    return error;
}

} // namespace

void check_writable(const fs::path& path, uint32_t width, uint32_t height) {
    check_place(path, width, height);
    // Some of OpenImageIO's writers fail only when they write (Zfile takes one channel): a small
    // image encoded now finds that out before any rendering.
    if (!is_ppm(path) && !is_png(path))
        encode(path, 2, 2, std::vector<uint8_t>(16, 128));
}

namespace {
FILE* g_written_stream = stdout;
}

void say_written(const fs::path& path, uint32_t width, uint32_t height, const std::string& what) {
    std::fprintf(g_written_stream, "wrote %s%s (%ux%u)\n", what.empty() ? "" : (what + " ").c_str(),
                 fs::absolute(path).lexically_normal().c_str(), width, height);
    std::fflush(g_written_stream);
}

void say_written_on_stderr() {
    g_written_stream = stderr;
}

void write_image(const fs::path& path, uint32_t width, uint32_t height,
                 const std::vector<uint8_t>& rgba) {
    check_place(path, width, height);
    const std::vector<uint8_t> bytes = encode(path, width, height, rgba);
    const fs::path target = through_links(path);
    const fs::path temp = make_partial(target);
    int error = write_file(temp, bytes);
    if (error == 0 && std::rename(temp.c_str(), target.c_str()) != 0)
        error = errno;
    if (error != 0) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw Error("cannot write " + path.string() + ": " + std::strerror(error));
    }
}

} // namespace lit
