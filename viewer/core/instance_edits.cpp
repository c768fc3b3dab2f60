#include "viewer/core/instance_edits.h"

#include <cstdio>

namespace squashpose::viewer {

int instanceAtFrame(const Layer& layer, int frame) {
  for (int i = 0; i < static_cast<int>(layer.instances.size()); ++i)
    if (layer.instances[i].frame == frame) return i;
  return -1;
}

std::string uniqueInstanceName(const Layer& layer, const std::string& base) {
  auto taken = [&](const std::string& n) {
    for (const PoseInstance& p : layer.instances)
      if (p.name == n) return true;
    return false;
  };
  if (!taken(base)) return base;
  for (int k = 2;; ++k) {
    const std::string n = base + "-" + std::to_string(k);
    if (!taken(n)) return n;
  }
}

namespace {
int appendInstance(Layer& layer, int frame) {
  PoseInstance p;
  char name[32];
  std::snprintf(name, sizeof name, "pose-%d", frame);
  p.name = uniqueInstanceName(layer, name);
  p.frame = frame;
  layer.instances.push_back(std::move(p));
  return static_cast<int>(layer.instances.size()) - 1;
}
}  // namespace

int storeInstance(Layer& layer, int frame, const Points3d& delta, const Points3d& original) {
  int i = instanceAtFrame(layer, frame);
  if (i < 0) i = appendInstance(layer, frame);
  PoseInstance& p = layer.instances[i];
  if (p.kind == scene::InstanceShape::Delta) {
    p.shape = delta;
  } else {
    p.kind = scene::InstanceShape::Sculpt;
    p.shape = original + delta;
  }
  return i;
}

int storeNullInstance(Layer& layer, int frame) {
  int i = instanceAtFrame(layer, frame);
  if (i < 0) i = appendInstance(layer, frame);
  PoseInstance& p = layer.instances[i];
  p.kind = scene::InstanceShape::Null;
  p.shape.resize(0, 3);
  p.sculptFile.clear();
  return i;
}

void removeInstance(Layer& layer, int index) {
  if (index < 0 || index >= static_cast<int>(layer.instances.size())) return;
  layer.instances.erase(layer.instances.begin() + index);
}

std::optional<std::string> renameInstance(Layer& layer, int index, const std::string& name) {
  if (index < 0 || index >= static_cast<int>(layer.instances.size())) return "no such instance";
  if (name.empty()) return "an instance needs a name";
  for (int i = 0; i < static_cast<int>(layer.instances.size()); ++i)
    if (i != index && layer.instances[i].name == name)
      return "the name \"" + name + "\" is already used in layer \"" + layer.name + "\"";
  layer.instances[index].name = name;
  return std::nullopt;
}

std::optional<std::string> retimeInstance(Layer& layer, int index, int frame, int first, int last) {
  if (index < 0 || index >= static_cast<int>(layer.instances.size())) return "no such instance";
  if (frame < first || frame > last)
    return "frame " + std::to_string(frame) + " is outside the shot (" + std::to_string(first) + ".." +
           std::to_string(last) + ")";
  const int other = instanceAtFrame(layer, frame);
  if (other >= 0 && other != index)
    return "instance \"" + layer.instances[other].name + "\" is already at frame " + std::to_string(frame) +
           " (same frame, same pose)";
  layer.instances[index].frame = frame;
  return std::nullopt;
}

}  // namespace squashpose::viewer
