// Loading a scene file is linear in its size for every list it holds:
// channels (the keys of one JSON object), keys of a transform and of a
// channel, layers, instances and pose features. Each benchmark loads a scene
// with n of one list, for n from 10k to 160k (160k channels took over a minute
// when the parser looked each key up in the object it was filling); the
// "per_element" counter stays flat and the fitted complexity is O(N) when
// loading is linear. Run: build/bench/squashpose_bench_scene_load.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>

#include "scene/scene_io.h"

namespace {

namespace fs = std::filesystem;
using namespace squashpose;

constexpr const char* kCube =
    "v -1 -1 -1\nv -1 -1 1\nv -1 1 -1\nv -1 1 1\nv 1 -1 -1\nv 1 -1 1\nv 1 1 -1\nv 1 1 1\n"
    "f 1 2 4 3\nf 5 7 8 6\nf 1 5 6 2\nf 3 4 8 7\nf 1 3 7 5\nf 2 6 8 4\n";

/// A folder holding cube.obj, for the scenes' "cage".
const fs::path& folder() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / "squashpose-bench-scene-load";
    fs::create_directories(d);
    std::ofstream(d / "cube.obj") << kCube;
    return d;
  }();
  return dir;
}

/// The pieces end to end. (Appended: gcc 12 warns falsely, -Wrestrict, on
/// `"literal" + std::string`.)
std::string cat(std::initializer_list<std::string_view> pieces) {
  std::string out;
  for (std::string_view p : pieces) out.append(p);
  return out;
}

/// `count` items made by `item(i)`, comma-separated.
std::string list(int count, const std::function<std::string(int)>& item) {
  std::string out;
  for (int i = 0; i < count; ++i) out.append(i ? "," : "").append(item(i));
  return out;
}

std::string channel(int i) { return cat({"\"c", std::to_string(i), "\": {\"keys\": [[1, 0]]}"}); }

std::string layer(const std::string& name, const std::string& features, const std::string& instances) {
  return cat(
      {"{\"name\": \"", name, "\", \"pose\": {\"features\": [", features, "]}, \"instances\": [", instances, "]}"});
}

std::string scene(const std::string& animation, const std::string& layers) {
  return cat({"{\"squashpose\": 1, \"cage\": \"cube.obj\", \"animation\": {\"frames\": [1, 100]", animation,
              "}, \"layers\": [", layers, "]}"});
}

const std::string kPosition = "{\"type\": \"position\", \"mask\": \"y\"}";

std::string sceneWith(const std::string& what, int n) {
  if (what == "channels") return scene(cat({", \"channels\": {", list(n, channel), "}"}), "");
  if (what == "transform_keys")
    return scene(cat({", \"transform\": {\"keys\": [",
                      list(n,
                           [](int i) {
                             return cat({"{\"frame\": ", std::to_string(i), ", \"translate\": [0, 1, 0]}"});
                           }),
                      "]}"}),
                 "");
  if (what == "channel_keys")
    return scene(cat({", \"channels\": {\"c\": {\"keys\": [",
                      list(n,
                           [](int i) {
                             return cat({"[", std::to_string(i), ", 0.5]"});
                           }),
                      "]}}"}),
                 "");
  if (what == "layers")
    return scene("", list(n, [](int i) { return layer(cat({"l", std::to_string(i)}), kPosition, ""); }));
  if (what == "instances")
    return scene("", layer("l", kPosition, list(n, [](int i) {
                             return cat({"{\"name\": \"i", std::to_string(i), "\", \"frame\": 1, \"null\": true}"});
                           })));
  // features: one channel feature per channel, each its own dimension
  return scene(cat({", \"channels\": {", list(n, channel), "}"}),
               layer("l",
                     list(n,
                          [](int i) {
                            return cat({"{\"type\": \"channel\", \"name\": \"c", std::to_string(i), "\"}"});
                          }),
                     ""));
}

void load(benchmark::State& state, const std::string& what) {
  const int n = static_cast<int>(state.range(0));
  const std::string text = sceneWith(what, n);
  const std::string path = (folder() / (what + ".json")).string();
  for (auto _ : state) benchmark::DoNotOptimize(scene::parseScene(text, path));
  state.SetComplexityN(n);
  state.counters["bytes"] = static_cast<double>(text.size());
  state.counters["per_element"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void registerAll() {
  for (const char* what : {"channels", "transform_keys", "channel_keys", "layers", "instances", "features"})
    benchmark::RegisterBenchmark(cat({"BM_LoadScene/", what}).c_str(), [what](benchmark::State& s) { load(s, what); })
        ->RangeMultiplier(2)
        ->Range(10000, 160000)
        ->Unit(benchmark::kMillisecond)
        ->Complexity(benchmark::oN);
}

const int kRegistered = (registerAll(), 0);

}  // namespace

BENCHMARK_MAIN();
