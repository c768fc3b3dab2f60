#include "viewer/gl/png_file.h"

#include "base/file_io.h"
#include "base/error.h"

// The implementation is private to this file (static), so it cannot clash with
// another copy of stb_image_write linked into the program.
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace squashpose::viewer {

void writePng(const std::string& path, const std::vector<std::uint8_t>& rgba, int width, int height) {
  std::string bytes;
  auto sink = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
  };
  // Alpha is written opaque: a capture of a viewport has no transparency.
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t i = 0, j = 0; i + 3 < rgba.size() + 1 && j < rgb.size(); i += 4, j += 3) {
    rgb[j] = rgba[i];
    rgb[j + 1] = rgba[i + 1];
    rgb[j + 2] = rgba[i + 2];
  }
  if (!stbi_write_png_to_func(sink, &bytes, width, height, 3, rgb.data(), width * 3))
    throw InputError(path + ": cannot encode PNG");
  writeFileAtomically(path, bytes);
}

}  // namespace squashpose::viewer
