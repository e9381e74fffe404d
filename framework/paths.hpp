// Where a build's files are, found from the running executable, so everything runs from any
// working directory: <build dir>/bin/<sample> finds <build dir>/shaders, /assets and /lib.
#pragma once

#include <filesystem>

namespace lit {

std::filesystem::path build_dir();
std::filesystem::path shader_dir(); // compiled SPIR-V
std::filesystem::path asset_dir();  // textures/, meshes/, models/
std::filesystem::path module_dir(); // liblit_oiio.so

} // namespace lit
