#include "paths.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>
#include <unistd.h>

namespace lit {

std::filesystem::path build_dir() {
    // Every executable of the build sits one level down: bin/, tests/ or tools/.
    static const std::filesystem::path dir =
        std::filesystem::read_symlink("/proc/self/exe").parent_path().parent_path();
    return dir;
}

std::filesystem::path shader_dir() {
    return build_dir() / "shaders";
}
std::filesystem::path asset_dir() {
    return build_dir() / "assets";
}
std::filesystem::path module_dir() {
    return build_dir() / "lib";
}

std::optional<std::string> why_unreadable(const std::filesystem::path& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    // Not found covers a path through a file, too ("x.gltf/"), which the system calls otherwise.
    if (ec && ec != std::errc::no_such_file_or_directory)
        return ec.message();
    if (status.type() == fs::file_type::not_found)
        return "no such file";
    if (status.type() == fs::file_type::directory)
        return "it is a directory";
    if (status.type() != fs::file_type::regular)
        return "it is not a regular file";
    if (access(path.c_str(), R_OK) != 0) // not readable by this user
        return std::strerror(errno);
    if (fs::file_size(path, ec) == 0)
        return ec ? ec.message() : "the file is empty";
    return std::nullopt;
}

} // namespace lit
