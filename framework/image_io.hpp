// Image files through OpenImageIO (the only translation unit that includes it).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace lit {

// Checks up front that `path` can be written (its directory exists, it is not a directory),
// so a bad --output fails before any rendering; throws Error naming the problem.
void check_writable(const std::filesystem::path& path);

// Writes 8-bit RGBA pixels (row 0 at the top) in the format the extension names. The file is
// written beside its final name and renamed, so a failure never leaves half a file behind.
void write_image(const std::filesystem::path& path, uint32_t width, uint32_t height,
                 const std::vector<uint8_t>& rgba);

} // namespace lit
