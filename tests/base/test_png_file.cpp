// The one PNG encoder: what it writes decodes (with stb_image's reader, not
// the writer under test) to the very pixels it was given, at 1x1 and at odd
// sizes; the same pixels give the same bytes; a file written from RGBA is
// opaque RGB; bad sizes and unwritable paths are InputErrors that leave no
// file behind.
#include <gtest/gtest.h>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/png_file.h"
#include "support/scratch_dir.h"

namespace squashpose {
namespace {

namespace fs = std::filesystem;

struct Decoded {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;
};

Decoded decode(const std::string& png) {
  Decoded d;
  unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                              static_cast<int>(png.size()), &d.width, &d.height, &d.channels, 0);
  if (data) {
    d.pixels.assign(data, data + static_cast<std::size_t>(d.width) * d.height * d.channels);
    stbi_image_free(data);
  }
  return d;
}

// Every byte different from its neighbours, so a swapped channel, a flipped
// row or a dropped column shows.
std::vector<std::uint8_t> pattern(int width, int height, int channels) {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * height * channels);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>((i * 37 + i / 7) % 256);
  return pixels;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) { return test::scratchDir("png-" + name); }

std::string refusal(int width, int height, const std::vector<std::uint8_t>& rgb) {
  try {
    encodePngRgb(width, height, rgb);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PngFile, RgbDecodesToThePixelsGiven) {
  for (const auto& [width, height] : {std::pair{1, 1}, {3, 2}, {1, 17}, {257, 3}}) {
    const std::vector<std::uint8_t> rgb = pattern(width, height, 3);
    const Decoded d = decode(encodePngRgb(width, height, rgb));
    EXPECT_EQ(d.width, width);
    EXPECT_EQ(d.height, height);
    EXPECT_EQ(d.channels, 3);
    EXPECT_EQ(d.pixels, rgb) << width << "x" << height;
  }
}

TEST(PngFile, SamePixelsSameBytes) {
  const std::vector<std::uint8_t> rgb = pattern(40, 30, 3);
  EXPECT_EQ(encodePngRgb(40, 30, rgb), encodePngRgb(40, 30, rgb));
  std::vector<std::uint8_t> other = rgb;
  other.back() ^= 1;
  EXPECT_NE(encodePngRgb(40, 30, rgb), encodePngRgb(40, 30, other));
}

TEST(PngFile, RgbaIsWrittenAsOpaqueRgb) {
  const fs::path dir = scratch("rgba");
  std::vector<std::uint8_t> rgba = pattern(5, 4, 4);
  for (std::size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 0;  // fully transparent: must not matter
  const fs::path path = dir / "capture.png";
  writePngAtomically(path.string(), 5, 4, rgba);
  const Decoded d = decode(readFile(path));
  ASSERT_EQ(d.channels, 3);
  ASSERT_EQ(d.width, 5);
  ASSERT_EQ(d.height, 4);
  for (std::size_t p = 0; p < 20; ++p)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(d.pixels[p * 3 + c], rgba[p * 4 + c]) << p << " " << c;
  std::vector<std::string> entries;
  for (const auto& e : fs::directory_iterator(dir)) entries.push_back(e.path().filename().string());
  EXPECT_EQ(entries, std::vector<std::string>{"capture.png"});  // no temporary left beside it
  fs::remove_all(dir);
}

TEST(PngFile, BadSizesAreRefused) {
  EXPECT_EQ(refusal(0, 4, {}), "PNG image 0x4: the size must be positive");
  EXPECT_EQ(refusal(2, -1, {}), "PNG image 2x-1: the size must be positive");
  EXPECT_EQ(refusal(2, 2, pattern(2, 2, 4)), "PNG image 2x2: 16 bytes of pixels, expected 12");
  EXPECT_EQ(refusal(2, 2, pattern(2, 1, 3)), "PNG image 2x2: 6 bytes of pixels, expected 12");
}

TEST(PngFile, UnwritablePathIsAnInputErrorAndWritesNothing) {
  const fs::path dir = scratch("unwritable");
  const fs::path path = dir / "missing-folder" / "capture.png";
  EXPECT_THROW(writePngAtomically(path.string(), 2, 2, pattern(2, 2, 4)), InputError);
  EXPECT_FALSE(fs::exists(dir / "missing-folder"));
  try {
    writePngAtomically((dir / "short.png").string(), 2, 2, pattern(2, 2, 3));
    ADD_FAILURE() << "RGB bytes passed as RGBA were accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "short.png").string() + ": PNG image 2x2: 12 bytes of pixels, expected 16");
  }
  EXPECT_FALSE(fs::exists(dir / "short.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace squashpose
