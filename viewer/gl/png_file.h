#pragma once
// PNG files of captured frames, written atomically like every output.
#include <cstdint>
#include <string>
#include <vector>

namespace squashpose::viewer {

/// rgba: width*height*4 bytes, top row first. Throws InputError if the file
/// cannot be written.
void writePng(const std::string& path, const std::vector<std::uint8_t>& rgba, int width, int height);

}  // namespace squashpose::viewer
