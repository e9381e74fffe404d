#include "image_io.hpp"

#include "vk.hpp"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

namespace lit {

namespace fs = std::filesystem;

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
