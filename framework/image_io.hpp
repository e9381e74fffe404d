// Image files: binary PPM and 8-bit PNG read and written directly (PNG decoded by stb_image,
// encoded with zlib), every other format through OpenImageIO, loaded as a module on first use.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace lit {

// 8-bit RGBA pixels, row 0 at the top. Grey images are replicated into RGB, and images with more
// bits per channel (16-bit PNG, EXR, ...) are converted, clamped to [0, 1].
struct ImageData {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

// Reads PPM, PNG and any format OpenImageIO reads; throws Error naming the file and what is wrong
// with it (missing, empty, truncated, not an image).
ImageData read_image(const std::filesystem::path& path);

// Decodes an image file held in memory (a glTF's embedded image). `name` says what it is for
// messages and, by its extension, which format to expect.
ImageData decode_image(std::span<const uint8_t> bytes, const std::string& name);

// Checks up front that `path` can be written (its directory exists, it is not a directory, its
// format can hold a `width` x `height` image when those are known, not 0), so a bad --output
// fails before any rendering; throws Error naming the problem.
void check_writable(const std::filesystem::path& path, uint32_t width = 0, uint32_t height = 0);

// Writes 8-bit RGBA pixels (row 0 at the top) in the format the extension names. The file is
// written beside its final name and renamed, so a failure never leaves half a file behind. Once
// guard_inputs() has been called, a file read since is refused: an output named like an input
// would destroy it.
void write_image(const std::filesystem::path& path, uint32_t width, uint32_t height,
                 const std::vector<uint8_t>& rgba);

// From now on, the files read (images, models, the files a model's uris name: note_input) are
// the run's inputs, which write_image refuses to replace. A sample's run calls it at its start;
// a program that writes what it read (a test, the asset generator) does not.
void guard_inputs();
void note_input(const std::filesystem::path& path);

// The file `path` names at the end of its chain of symbolic links (`path` itself when it is none),
// as a write into it would reach; throws Error for a chain that loops.
std::filesystem::path through_links(std::filesystem::path path);

// Says that `path` was written, on one line: "wrote [WHAT ]PATH (WxH)", PATH absolute. On
// standard output, or on standard error once --batch has asked (its standard output holds
// nothing but its replies).
void say_written(const std::filesystem::path& path, uint32_t width, uint32_t height,
                 const std::string& what = {});
void say_written_on_stderr();

} // namespace lit
