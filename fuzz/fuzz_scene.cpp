// The scene loader: JSON text of a scene, loaded beside the bundled cages,
// sculpts and per-vertex frames (a scratch folder links them in, so the seeds
// from assets/ and the broken-scene corpus find what they name). Oracle: a
// scene that loads writes JSON that loads back and writes the same bytes.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "base/error.h"
#include "scene/scene_io.h"

namespace {

namespace fs = std::filesystem;
namespace scene = squashpose::scene;

void linkEach(const fs::path& from, const fs::path& into) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(from, ec))
    if (entry.is_regular_file()) fs::create_symlink(entry.path(), into / entry.path().filename(), ec);
}

// ROOT/assets -> the source assets; ROOT/s/c/e/ holds links to every asset
// file, frames/ (walk's and the corpus's) and files/ (the corpus's).
fs::path makeSceneFolder() {
  char name[] = "/tmp/squashpose_fuzz_scene_XXXXXX";
  const fs::path root = ::mkdtemp(name);
  const fs::path source = SQUASHPOSE_SOURCE_DIR;
  const fs::path dir = root / "s" / "c" / "e";
  fs::create_directories(dir / "frames");
  std::error_code ec;
  fs::create_directory_symlink(source / "assets", root / "assets", ec);
  for (const char* folder : {"assets/ball", "assets/punch", "assets/walk", "assets/cages"})
    linkEach(source / folder, dir);
  linkEach(source / "assets/walk/frames", dir / "frames");
  linkEach(source / "tests/scene/broken_scenes/frames", dir / "frames");
  fs::create_directory_symlink(source / "tests/scene/broken_scenes/files", dir / "files", ec);
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = (makeSceneFolder() / "fuzz.json").string();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const std::string json = scene::sceneToJson(scene::parseScene(text, path));
    const std::string again = scene::sceneToJson(scene::parseScene(json, path));
    if (again != json) {
      std::fprintf(stderr, "scene round trip changed the JSON:\n%s\n---\n%s\n", json.c_str(), again.c_str());
      std::abort();
    }
  } catch (const squashpose::InputError&) {
    // refused: the message may list several problems, one per line
  }
  return 0;
}
