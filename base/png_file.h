#pragma once
// PNG images, one encoder for the whole project (stb_image_write): the pose
// plot of a bake and the viewer's captures. 8-bit, top row first, no
// metadata, so the same pixels always give the same bytes.
#include <cstdint>
#include <span>
#include <string>

namespace squashpose {

/// PNG bytes of an RGB image: width*height*3 bytes. Throws InputError when the
/// size is not positive or does not match the pixels, or encoding fails.
std::string encodePngRgb(int width, int height, std::span<const std::uint8_t> rgb);

/// Writes an RGBA image (width*height*4 bytes, e.g. a framebuffer read back)
/// to `path` as an opaque RGB PNG — alpha is dropped, a capture has no
/// transparency — through writeFileAtomically. Throws InputError as above, or
/// when the file cannot be written.
void writePngAtomically(const std::string& path, int width, int height, std::span<const std::uint8_t> rgba);

}  // namespace squashpose
