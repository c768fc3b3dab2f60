// loadGltf / parseGltf: tinygltf parses the JSON and the buffers; everything
// that decides a position is then read and checked here (gltf_mesh.cpp,
// gltf_scene.cpp), so a message can name the JSON path. Images are not
// decoded (a cage has no texture) and external files are looked up only
// beside the glTF file, never in the working directory.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include "base/error.h"
#include "base/file_io.h"
#include "base/problem_list.h"
#include "base/text_quote.h"
#include "cage/gltf.h"
#include "cage/gltf_parts.h"

namespace squashpose::cage {
namespace {

namespace fs = std::filesystem;

/// The file-system callbacks tinygltf reads external buffers through: only
/// files under `folder` exist; the first one asked for and missing is kept
/// for the message.
struct ExternalFiles {
  std::string folder;  ///< "" = none
  std::string missing;
};

bool externalExists(const std::string& path, void* user) {
  auto& files = *static_cast<ExternalFiles*>(user);
  std::error_code ec;
  const bool inside = !files.folder.empty() && path.rfind(files.folder + "/", 0) == 0;
  if (inside && fs::is_regular_file(path, ec)) return true;
  if (inside && files.missing.empty()) files.missing = path;
  return false;
}

std::string expandNothing(const std::string& path, void*) { return path; }

bool readExternal(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  if (!externalExists(path, user)) {
    if (err) *err += "not found: " + path;
    return false;
  }
  try {
    const std::string bytes = readWholeFile(path);
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const InputError& e) {
    if (err) *err += e.what();
    return false;
  }
}

bool writeNothing(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

/// tinygltf's first line of error, cut as a quoted token is: its parse errors
/// echo what they last read of the file.
std::string firstLine(const std::string& text) {
  constexpr std::size_t kMaxChars = 120;
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
  if (line.empty()) return "not a glTF file tinygltf can parse";
  if (line.size() > kMaxChars) line = line.substr(0, kMaxChars) + "...";
  return line;
}

tinygltf::Model parseModel(const std::string& bytes, bool binary, const std::string& name, const std::string& baseDir) {
  ExternalFiles files{baseDir, ""};
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skipImage, nullptr);
  loader.SetFsCallbacks({externalExists, expandNothing, readExternal, writeNothing, &files});
  tinygltf::Model model;
  std::string err, warn;
  if (bytes.size() > 0xffffffffu) throw InputError(name + ": larger than 4 GB, which glTF cannot address");
  const bool ok =
      binary
          ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                        static_cast<unsigned>(bytes.size()), baseDir)
          : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), baseDir);
  if (ok) return model;
  // tinygltf reads the buffers in order and keeps each it read, so the count
  // it kept is the index of the one that failed.
  const std::string buffer = "buffers[" + std::to_string(model.buffers.size()) + "]";
  if (!files.missing.empty())
    throw InputError(name + ": " + buffer + ".uri: external buffer not found: " +
                     quotedToken(fs::path(files.missing).lexically_relative(files.folder).generic_string()));
  if (err.find("buffer") != std::string::npos || err.find("File size mismatch") != std::string::npos ||
      err.find("size mismatch") != std::string::npos)
    throw InputError(name + ": " + buffer + ": " + firstLine(err));
  throw InputError(name + ": " + firstLine(err));
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

int GltfCharacter::jointNamed(const std::string& name) const {
  for (std::size_t j = 0; j < jointNodes.size(); ++j)
    if (nodes[static_cast<std::size_t>(jointNodes[j])].name == name) return static_cast<int>(j);
  return -1;
}

std::string gltfClipLabel(const GltfCharacter& character, int clip) {
  const std::string& name = character.clips[static_cast<std::size_t>(clip)].name;
  return name.empty() ? std::to_string(clip) : name;
}

std::string gltfNamesText(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size() && i < kMaxListedProblems; ++i)
    text += (i ? ", " : "") + quotedToken(names[i]);
  if (const std::string more = moreProblemsText(names.size(), "names"); !more.empty()) text += ", " + more;
  return text;
}

int findGltfClip(const GltfCharacter& character, const std::string& label) {
  std::vector<std::string> names;
  for (int c = 0; c < static_cast<int>(character.clips.size()); ++c) {
    if (gltfClipLabel(character, c) == label) return c;
    names.push_back(gltfClipLabel(character, c));
  }
  const std::string what = ": animations: no clip named " + quotedToken(label);
  if (character.clips.empty()) throw InputError(character.file + what + " (the file has no animation)");
  throw InputError(character.file + what + " (the file has: " + gltfNamesText(names) + ")");
}

bool isGltfPath(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".gltf" || ext == ".glb";
}

GltfCharacter parseGltf(const std::string& bytes, bool binary, const std::string& name, const std::string& baseDir,
                        const GltfReadOptions& options, LoadReport* report) {
  const tinygltf::Model model = parseModel(bytes, binary, name, baseDir);
  GltfCharacter out;
  out.file = name;
  readGltfNodes(model, name, out);
  readGltfMesh(model, name, options, out, report);
  readGltfClips(model, name, out);
  return out;
}

GltfCharacter loadGltf(const std::string& path, const GltfReadOptions& options, LoadReport* report) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a glTF file");
  const std::string ext = lowerExtension(path);
  if (ext != ".gltf" && ext != ".glb")
    throw InputError(path + ": unknown glTF file type " + quotedToken(ext) + " (expected .gltf or .glb)");
  const std::string folder = fs::absolute(fs::path(path)).parent_path().lexically_normal().string();
  return parseGltf(readWholeFile(path), ext == ".glb", path, folder, options, report);
}

}  // namespace squashpose::cage
