// The interface of the OpenImageIO module (oiio_module.cpp), loaded with dlopen by image_io.cpp.
// Each function returns 0 on success, or writes a one-line reason into `err` and returns 1.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

// The largest side of an image file that is read, checked before its pixels are decoded: a small
// file can claim a huge image (a PNG of 1.5 MB decodes to 40000x40000, 6 GB). No image of the
// suite's can be larger on lavapipe (maxImageDimension2D).
#define LIT_MAX_IMAGE_SIDE 16384u

// Why an image of `width` x `height` is not read, or nothing; for both image_io.cpp's own readers
// and the module's.
inline std::string lit_image_size_problem(uint64_t width, uint64_t height) {
    if (width <= LIT_MAX_IMAGE_SIDE && height <= LIT_MAX_IMAGE_SIDE)
        return {};
    return "it is " + std::to_string(width) + "x" + std::to_string(height) + ", larger than " +
           std::to_string(LIT_MAX_IMAGE_SIDE) + " pixels a side";
}

extern "C" {

struct LitPixels {
    uint32_t width, height;
    uint8_t* rgba; // 8-bit RGBA, row 0 at the top; release with lit_oiio_free
};

// Reads the file `name`, or, when `bytes` is not null, the image held there (`name` then only
// names its format by extension).
int lit_oiio_read(const char* name, const uint8_t* bytes, size_t size, LitPixels* out, char* err,
                  size_t err_size);
// Whether `format_name`'s extension names a format that can be written, at `width` x `height`
// when those are known (not 0).
int lit_oiio_can_write(const char* format_name, uint32_t width, uint32_t height, char* err,
                       size_t err_size);
// Encodes RGBA8 pixels in the format `format_name`'s extension names, into `*bytes`, `*size`
// long; release with lit_oiio_free.
int lit_oiio_encode(const char* format_name, uint32_t width, uint32_t height, const uint8_t* rgba,
                    uint8_t** bytes, size_t* size, char* err, size_t err_size);
void lit_oiio_free(uint8_t* pixels);
}
