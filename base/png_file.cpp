#include "base/png_file.h"

#include <vector>

#include "base/error.h"
#include "base/file_io.h"

// The implementation is private to this file (static), so it cannot clash with
// another copy of stb_image_write linked into the program (tinygltf has one).
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace squashpose {
namespace {

void appendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

void requireSize(int width, int height, int channels, std::size_t bytes) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0) throw InputError("PNG image " + size + ": the size must be positive");
  const std::size_t expected = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * channels;
  if (bytes != expected)
    throw InputError("PNG image " + size + ": " + std::to_string(bytes) + " bytes of pixels, expected " +
                     std::to_string(expected));
}

}  // namespace

std::string encodePngRgb(int width, int height, std::span<const std::uint8_t> rgb) {
  requireSize(width, height, 3, rgb.size());
  std::string png;
  if (!stbi_write_png_to_func(appendBytes, &png, width, height, 3, rgb.data(), width * 3))
    throw InputError("PNG image " + std::to_string(width) + "x" + std::to_string(height) + ": cannot be encoded");
  return png;
}

void writePngAtomically(const std::string& path, int width, int height, std::span<const std::uint8_t> rgba) {
  std::string png;
  try {
    requireSize(width, height, 4, rgba.size());
    std::vector<std::uint8_t> rgb(rgba.size() / 4 * 3);
    for (std::size_t i = 0, j = 0; j < rgb.size(); i += 4, j += 3) {
      rgb[j] = rgba[i];
      rgb[j + 1] = rgba[i + 1];
      rgb[j + 2] = rgba[i + 2];
    }
    png = encodePngRgb(width, height, rgb);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());  // the message names the file, as every write error does
  }
  writeFileAtomically(path, png);
}

}  // namespace squashpose
