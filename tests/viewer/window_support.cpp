#include "window_support.h"

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb_image.h>
#pragma GCC diagnostic pop

namespace window {

bool readPng(const std::string& path, Image& out) {
  int n = 0;
  unsigned char* data = stbi_load(path.c_str(), &out.width, &out.height, &n, 3);
  if (!data) return false;
  out.rgb.assign(data, data + static_cast<std::size_t>(out.width) * out.height * 3);
  stbi_image_free(data);
  return true;
}

}  // namespace window
