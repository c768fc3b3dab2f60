// loadCage: the one entry point that picks a reader by extension and always
// validates what it read.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cage/cage_io.h"
#include "base/error.h"
#include "base/file_io.h"

namespace squashpose::cage {
namespace {

/// The cage file's bytes (base/file_io.h), with a clearer word for a folder.
std::string readCageFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(path + ": is a directory, not a cage file");
  return readWholeFile(path);
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

Cage loadCage(const std::string& path, Scheme scheme, LoadReport* report) {
  const std::string ext = lowerExtension(path);
  if (ext == ".obj") return parseObj(readCageFile(path), path, scheme, report);
  if (ext == ".off") return parseOff(readCageFile(path), path, scheme, report);
  if (ext == ".ply") return parsePly(readCageFile(path), path, scheme, report);
  throw InputError(path + ": unknown cage file type '" + ext + "' (expected .obj, .off or .ply)");
}

Cage loadCage(const std::string& path, LoadReport* report) { return loadCage(path, Scheme::CatmullClark, report); }

}  // namespace squashpose::cage
