#include "paths.hpp"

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

} // namespace lit
