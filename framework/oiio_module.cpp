// The only code that touches OpenImageIO, built as a module (lib/liblit_oiio.so) that
// image_io.cpp loads on first use. Debian's OpenImageIO pulls in OpenCV's video I/O and OpenVDB,
// which cost half a second and over 100 MB at load, so a sample that reads and writes no image
// file, or only the built-in PPM, never loads it.
#include "oiio_module.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/common_interface_defs.h>
#endif
#include <sstream>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

namespace {

// OpenImageIO's errors come as lines, one per layer (OpenImageIO, the codec, libpng); the caller
// prints one line, so they are joined, each said once.
int fail(char* err, size_t size, const std::string& why) {
    std::string joined;
    std::istringstream lines(why);
    for (std::string line; std::getline(lines, line);)
        if (!line.empty() && joined.find(line) == std::string::npos)
            joined += (joined.empty() ? "" : "; ") + line;
    std::snprintf(err, size, "%s", joined.empty() ? "unknown OpenImageIO error" : joined.c_str());
    return 1;
}

// libpng, under OpenImageIO, prints a bad file's error to stderr itself ("libpng error: ..."),
// as well as through OpenImageIO, whose message the caller reports. So stderr goes to /dev/null
// while an image is read (at setup, where nothing else prints), and a bad file stays one line.
// AddressSanitizer's report of an error in there still goes to the real stderr.
class QuietStderr {
public:
    QuietStderr() {
        std::fflush(stderr);
        saved_ = fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 0);
        const int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
        if (saved_ >= 0 && null >= 0) {
            report_to(saved_);
            dup2(null, STDERR_FILENO);
        }
        if (null >= 0)
            close(null);
    }
    ~QuietStderr() {
        std::fflush(stderr);
        if (saved_ >= 0) {
            dup2(saved_, STDERR_FILENO);
            report_to(STDERR_FILENO);
            close(saved_);
        }
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

private:
    static void report_to([[maybe_unused]] int fd) {
#if defined(__SANITIZE_ADDRESS__)
        // Unless ASAN_OPTIONS sends reports elsewhere (log_path=FILE, stdout or stderr).
        const char* options = std::getenv("ASAN_OPTIONS");
        if (options == nullptr || std::strstr(options, "log_path") == nullptr)
            __sanitizer_set_report_fd(reinterpret_cast<void*>(intptr_t(fd)));
#endif
    }

    int saved_ = -1;
};

// The format whose reader takes files named like `name` ("png" for x.PNG), or empty.
std::string reader_format(const std::string& name) {
    std::string ext = OIIO::Filesystem::extension(name, false);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    for (const auto& [format, extensions] : OIIO::get_extension_map())
        if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end())
            return format;
    return {};
}

// Reads the open image into 8-bit RGBA; grey is replicated into RGB.
int read_open(OIIO::ImageInput& in, LitPixels* out, char* err, size_t err_size) {
    const OIIO::ImageSpec& spec = in.spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return fail(err, err_size, "it has no pixels");
    if (const std::string why = lit_image_size_problem(uint64_t(spec.width), uint64_t(spec.height));
        !why.empty())
        return fail(err, err_size, why);
    const int channels = spec.nchannels;
    const size_t count = size_t(spec.width) * size_t(spec.height);
    std::vector<uint8_t> raw(count * size_t(channels));
    // A reader can return success and leave an error: libjpeg and libtiff go on past the end
    // of a truncated file and report it only as a warning, with the rest of the image grey.
    if (!in.read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, raw.data()) || in.has_error())
        return fail(err, err_size, in.geterror());
    auto* rgba = static_cast<uint8_t*>(std::malloc(count * 4));
    if (!rgba)
        return fail(err, err_size, "out of memory");
    for (size_t i = 0; i < count; ++i) {
        const uint8_t* p = &raw[i * size_t(channels)];
        uint8_t* q = &rgba[i * 4];
        if (channels < 3) { // grey, or grey + alpha
            q[0] = q[1] = q[2] = p[0];
            q[3] = channels == 2 ? p[1] : 255;
        } else {
            std::memcpy(q, p, 3);
            q[3] = channels >= 4 ? p[3] : 255;
        }
    }
    *out = {uint32_t(spec.width), uint32_t(spec.height), rgba};
    return 0;
}

// Limits of Debian's OpenImageIO writers that the writers do not check themselves. Its GIF
// writer crashes (a segmentation fault) on frames of more than about 2^24 pixels.
constexpr uint64_t kGifMaxPixels = uint64_t(1) << 24;

int check_size(const OIIO::ImageOutput& out, uint32_t width, uint32_t height, char* err,
               size_t err_size) {
    if (std::strcmp(out.format_name(), "gif") == 0 && uint64_t(width) * height > kGifMaxPixels)
        return fail(err, err_size,
                    "GIF output holds at most " + std::to_string(kGifMaxPixels) +
                        " pixels (4096x4096), and this image has " +
                        std::to_string(uint64_t(width) * height));
    return 0;
}

} // namespace

extern "C" {

int lit_oiio_read(const char* name, const uint8_t* bytes, size_t size, LitPixels* out, char* err,
                  size_t err_size) {
    const QuietStderr quiet;
    OIIO::Filesystem::IOMemReader memory(bytes, size);
    OIIO::Filesystem::IOProxy* proxy = &memory;
    // Unassociated alpha: a colour map keeps its colour where its alpha is partial.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    if (bytes)
        config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    // Bytes in memory (a glTF's image) may be of any format OpenImageIO reads, whatever name
    // they came with. A file is tried by the reader of its extension alone: given a file that
    // reader refuses, or an extension it has no reader for, OpenImageIO tries every reader in
    // turn, and some read the whole file to refuse it (PNM's takes minutes over a large file
    // of zeros).
    std::unique_ptr<OIIO::ImageInput> in;
    if (bytes) {
        in = OIIO::ImageInput::open(name, &config, proxy);
        if (!in)
            return fail(err, err_size, OIIO::geterror());
    } else {
        const std::string format = reader_format(name);
        if (format.empty())
            return fail(err, err_size, "no image format for its extension");
        in = OIIO::ImageInput::create(format, false, &config);
        if (!in)
            return fail(err, err_size, OIIO::geterror());
        OIIO::ImageSpec spec;
        if (!in->open(name, spec, config)) {
            const std::string why = in->geterror();
            return fail(err, err_size,
                        why.empty() ? "not a " + format + " file its reader can read" : why);
        }
    }
    return read_open(*in, out, err, err_size);
}

int lit_oiio_can_write(const char* format_name, uint32_t width, uint32_t height, char* err,
                       size_t err_size) {
    const auto out = OIIO::ImageOutput::create(format_name);
    return out ? check_size(*out, width, height, err, err_size)
               : fail(err, err_size, "no image format for its extension");
}

int lit_oiio_encode(const char* format_name, uint32_t width, uint32_t height, const uint8_t* rgba,
                    uint8_t** bytes, size_t* size, char* err, size_t err_size) {
    auto out = OIIO::ImageOutput::create(format_name);
    if (!out)
        return fail(err, err_size, "no image format for its extension");
    if (check_size(*out, width, height, err, err_size))
        return 1;
    // A format without alpha (Radiance HDR refuses four channels) gets the colour alone.
    const int channels = out->supports("alpha") ? 4 : 3;
    OIIO::ImageSpec spec(int(width), int(height), channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1); // store the pixels as they are
    // In memory, where a write cannot fail: the caller writes the bytes and reports a full disk.
    // Writers that stop at a failed write said nothing (BMP, WebP: a truncated file and success)
    // or ended the process (libjpeg, "out of disk space?"). A writer that writes only to a named
    // file gets a memory file's name.
    OIIO::Filesystem::IOVecOutput memory;
    OIIO::Filesystem::IOProxy* proxy = &memory;
    std::string name = format_name;
    int memfd = -1;
    if (out->supports("ioproxy")) {
        spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    } else {
        memfd = memfd_create("lit-image", MFD_CLOEXEC);
        if (memfd < 0)
            return fail(err, err_size, std::strerror(errno));
        name = "/proc/self/fd/" + std::to_string(memfd);
        // The HEIF writer picks its codec by the file's extension, which this name lacks.
        if (OIIO::Strutil::iends_with(format_name, ".avif"))
            spec.attribute("Compression", "avif");
    }
    // OpenImageIO's HEIF writer copies whole rows of libheif's padded width (256 bytes for a
    // 4-pixel row) out of the rows it is given: the pixels go in a copy with a row's room after.
    const size_t row = size_t(width) * 4, bytes_in = row * height;
    std::vector<uint8_t> pixels(bytes_in + row + 4096);
    std::memcpy(pixels.data(), rgba, bytes_in);
    int result = 0;
    if (!out->open(name, spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data(), 4) ||
        !out->close())
        result = fail(err, err_size, out->geterror());
    std::vector<unsigned char>& encoded = memory.buffer();
    if (memfd >= 0) {
        if (result == 0) {
            encoded.resize(size_t(lseek(memfd, 0, SEEK_END)));
            // A memory file is a file too: one as long as the file size limit was cut there, and
            // these writers do not check their writes.
            rlimit limit{};
            if (getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
                encoded.size() >= limit.rlim_cur)
                result = fail(err, err_size, std::strerror(EFBIG));
            else if (pread(memfd, encoded.data(), encoded.size(), 0) != ssize_t(encoded.size()))
                result = fail(err, err_size, std::strerror(errno));
        }
        close(memfd);
    }
    if (result != 0)
        return result;
    *size = encoded.size();
    *bytes = static_cast<uint8_t*>(std::malloc(std::max<size_t>(1, encoded.size())));
    if (!*bytes)
        return fail(err, err_size, "out of memory");
    if (!encoded.empty()) // a writer can write nothing (the caller says so)
        std::memcpy(*bytes, encoded.data(), encoded.size());
    return 0;
}

void lit_oiio_free(uint8_t* pixels) {
    std::free(pixels);
}

} // extern "C"
