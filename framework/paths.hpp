// Where a build's files are, found from the running executable, so everything runs from any
// working directory: <build dir>/bin/<sample> finds <build dir>/shaders, /assets and /lib.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace lit {

std::filesystem::path build_dir();
std::filesystem::path shader_dir(); // compiled SPIR-V
std::filesystem::path asset_dir();  // textures/, meshes/, models/
std::filesystem::path module_dir(); // liblit_oiio.so

// Why `path` cannot be read as a file ("no such file", "it is a directory", "it is not a regular
// file", "the file is empty", or what the system says, e.g. about a symbolic link loop); nothing
// when it can. A FIFO or a device is refused: reading it could block for ever.
std::optional<std::string> why_unreadable(const std::filesystem::path& path);

} // namespace lit
