// A baked GLB imported into Blender (Debian's 3.4, its own glTF importer):
// one shape key per pose instance, shape-key and object animation, and the
// evaluated mesh at a frame equal to squashpose's own OBJ of that frame to
// 1e-4. Vertices are matched as point sets (nearest neighbour both ways), as
// an importer may reorder them. Skips when Blender is not installed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/test_bake_support.h"
#include "bake/bake.h"
#include "scene/scene_io.h"

namespace sp = squashpose;
namespace fs = std::filesystem;
using namespace squashpose::deformer;
using namespace squashpose::scene;
using namespace squashpose::bake;

namespace {

struct BlenderView {
  std::map<std::string, std::string> info;  // "# key=value" lines
  std::vector<std::string> shapeKeys;
  std::vector<Eigen::Vector3d> vertices;
};

BlenderView readBlenderCsv(const fs::path& path) {
  BlenderView view;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# ", 0) == 0) {
      const std::size_t eq = line.find('=');
      const std::string key = line.substr(2, eq - 2), value = line.substr(eq + 1);
      if (key == "shape_key")
        view.shapeKeys.push_back(value);
      else
        view.info[key] = value;
      continue;
    }
    Eigen::Vector3d v;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &v.x(), &v.y(), &v.z()) == 3) view.vertices.push_back(v);
  }
  return view;
}

bool haveBlender() { return sp::test::runShell("command -v blender > /dev/null 2>&1") == 0; }

// Imports `glb` into Blender and reads back the evaluated mesh at `frame`.
BlenderView blenderAt(const fs::path& glb, int frame, const fs::path& scratch) {
  const fs::path csv = scratch / ("blender_" + std::to_string(frame) + ".csv");
  const fs::path log = scratch / ("blender_" + std::to_string(frame) + ".log");
  const std::string script = std::string(SQUASHPOSE_SOURCE_DIR) + "/tests/tools/blender_import.py";
  const std::string command = "blender -b --factory-startup --python " + sp::test::shellQuote(script) + " -- " +
                              sp::test::shellQuote(glb.string()) + " " + std::to_string(frame) + " " +
                              sp::test::shellQuote(csv.string()) + " > " + sp::test::shellQuote(log.string()) + " 2>&1";
  EXPECT_EQ(sp::test::runShell(command), 0) << sp::test::fileBytes(log);
  EXPECT_TRUE(fs::exists(csv)) << sp::test::fileBytes(log);
  return readBlenderCsv(csv);
}

void expectBlenderMatches(const Scene& scene, const std::string& name, const std::vector<int>& frames, int instances) {
  const fs::path dir = sp::test::freshDir("blender-" + name);
  BakeOptions options;
  options.outDir = dir.string();
  options.name = name;
  options.formats = std::vector<std::string>{"glb", "obj"};
  bake(scene, options);
  for (int frame : frames) {
    const BlenderView view = blenderAt(dir / (name + ".glb"), frame, dir);
    EXPECT_EQ(static_cast<int>(view.shapeKeys.size()), instances) << name;
    EXPECT_EQ(view.info.count("shape_key_fcurves") ? std::stoi(view.info.at("shape_key_fcurves")) : -1, instances);
    // Location, quaternion rotation and scale: 3 + 4 + 3 fcurves on the object.
    EXPECT_EQ(view.info.count("object_fcurves") ? std::stoi(view.info.at("object_fcurves")) : -1, 10);
    char file[64];
    std::snprintf(file, sizeof file, "%s_%04d.obj", name.c_str(), frame);
    const sp::test::ObjVertices ours = sp::test::readObjVertices(dir / file);
    ASSERT_EQ(view.vertices.size(), ours.positions.size()) << name << " frame " << frame;
    EXPECT_LT(sp::test::hausdorffOneWay(view.vertices, ours.positions), 1e-4) << name << " frame " << frame;
    EXPECT_LT(sp::test::hausdorffOneWay(ours.positions, view.vertices), 1e-4) << name << " frame " << frame;
  }
}

}  // namespace

TEST(BakeBlender, CubeImportsWithShapeKeysAndAnimation) {
  if (!haveBlender()) GTEST_SKIP() << "blender is not installed (scripts/bootstrap installs it)";
  // The lattice layer adds two more instances; frames where several act at once.
  // Five instances, two of them null: three shape keys (a null one would move nothing).
  const Scene scene = sp::test::makeExportScene(48, true);
  expectBlenderMatches(scene, "cube", {1, 20, 26, 37}, 3);
}

TEST(BakeBlender, BallExampleImportsWithShapeKeysAndAnimation) {
  if (!haveBlender()) GTEST_SKIP() << "blender is not installed (scripts/bootstrap installs it)";
  const fs::path path = fs::path(SQUASHPOSE_SOURCE_DIR) / "assets/ball/ball.json";
  if (!fs::exists(path)) GTEST_SKIP() << "assets/ball is not there";
  const Scene scene = loadScene(path.string());
  int instances = 0;
  for (const Layer& layer : scene.layers)
    if (layer.enabled)
      for (const PoseInstance& i : layer.instances) instances += i.enabled && i.kind != InstanceShape::Null;
  const int last = scene.animation.range.last;
  expectBlenderMatches(scene, "ball", {scene.animation.range.first, 15, 33, last}, instances);
}
