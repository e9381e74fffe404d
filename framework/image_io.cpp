#include "image_io.hpp"

#include "vk.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <unistd.h>

namespace lit {

namespace fs = std::filesystem;

namespace {

// Reads the open image `in` into 8-bit RGBA.
ImageData read_open(OIIO::ImageInput& in, const std::string& what) {
    const OIIO::ImageSpec& spec = in.spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw Error("cannot read " + what + ": it has no pixels");
    const int channels = spec.nchannels;
    std::vector<uint8_t> raw(size_t(spec.width) * spec.height * channels);
    if (!in.read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, raw.data()))
        throw Error("cannot read " + what + ": " + in.geterror());
    ImageData out{uint32_t(spec.width), uint32_t(spec.height), {}};
    out.rgba.resize(size_t(out.width) * out.height * 4);
    for (size_t i = 0, n = size_t(out.width) * out.height; i < n; ++i) {
        const uint8_t* p = &raw[i * channels];
        uint8_t* q = &out.rgba[i * 4];
        if (channels < 3) { // grey, or grey + alpha
            q[0] = q[1] = q[2] = p[0];
            q[3] = channels == 2 ? p[1] : 255;
        } else {
            q[0] = p[0];
            q[1] = p[1];
            q[2] = p[2];
            q[3] = channels >= 4 ? p[3] : 255;
        }
    }
    return out;
}

} // namespace

ImageData read_image(const fs::path& path) {
    const std::string what = path.string();
    std::error_code ec;
    if (!fs::exists(path, ec))
        throw Error("cannot read " + what + ": no such file");
    if (fs::is_directory(path, ec))
        throw Error("cannot read " + what + ": it is a directory");
    if (fs::file_size(path, ec) == 0)
        throw Error("cannot read " + what + ": the file is empty");
    // Unassociated alpha: colour maps keep their colour where alpha is partial.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(what, &config);
    if (!in)
        throw Error("cannot read " + what + ": " + OIIO::geterror());
    return read_open(*in, what);
}

ImageData decode_image(std::span<const uint8_t> bytes, const std::string& name) {
    if (bytes.empty())
        throw Error("cannot read " + name + ": no data");
    OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
    OIIO::Filesystem::IOProxy* proxy = &memory;
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    auto in = OIIO::ImageInput::open(name, &config, proxy);
    if (!in)
        throw Error("cannot read " + name + ": " + OIIO::geterror());
    return read_open(*in, name);
}

void check_writable(const fs::path& path) {
    const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    std::error_code ec;
    if (fs::is_directory(path, ec))
        throw Error("cannot write " + path.string() + ": it is a directory");
    if (!fs::is_directory(dir, ec))
        throw Error("cannot write " + path.string() + ": directory " + dir.string() +
                    " does not exist");
    if (access(dir.c_str(), W_OK) != 0)
        throw Error("cannot write " + path.string() + ": directory " + dir.string() +
                    " is not writable");
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out)
        throw Error("cannot write " + path.string() + ": no image format for its extension");
}

void write_image(const fs::path& path, uint32_t width, uint32_t height,
                 const std::vector<uint8_t>& rgba) {
    check_writable(path);
    // The temporary keeps the real extension, which is how OpenImageIO picks the format.
    const fs::path temp =
        path.parent_path() / ("." + path.stem().string() + ".partial" + path.extension().string());
    auto out = OIIO::ImageOutput::create(path.string());
    OIIO::ImageSpec spec(int(width), int(height), 4, OIIO::TypeDesc::UINT8);
    bool ok = out && out->open(temp.string(), spec) &&
              out->write_image(OIIO::TypeDesc::UINT8, rgba.data()) && out->close();
    if (!ok) {
        std::string why = out ? out->geterror() : OIIO::geterror();
        std::error_code ec;
        fs::remove(temp, ec);
        throw Error("cannot write " + path.string() + ": " + why);
    }
    std::error_code ec;
    fs::rename(temp, path, ec);
    if (ec) {
        fs::remove(temp, ec);
        throw Error("cannot write " + path.string() + ": " + ec.message());
    }
}

} // namespace lit
