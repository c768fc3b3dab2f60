#include "bench/blender_subsurf.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>

namespace squashpose::bench {
namespace {

bool blenderOnPath() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((dir + "/blender").c_str(), X_OK) == 0) return true;
  return false;
}

}  // namespace

std::optional<double> blenderSubsurfMsPerFrame(int k, int level, int keys, int frames) {
  const char* wanted = std::getenv("SQUASHPOSE_BENCH_BLENDER");
  if ((wanted && std::strcmp(wanted, "0") == 0) || !blenderOnPath()) return std::nullopt;
  const std::string command = "blender -b --factory-startup --python '" SQUASHPOSE_SOURCE_DIR
                              "/bench/blender_subsurf.py' -- " +
                              std::to_string(k) + " " + std::to_string(level) + " " + std::to_string(keys) + " " +
                              std::to_string(frames) + " 2>/dev/null";
  FILE* child = ::popen(command.c_str(), "r");
  if (!child) return std::nullopt;
  std::optional<double> ms;
  char line[512];
  while (std::fgets(line, sizeof line, child))
    if (const char* at = std::strstr(line, "SUBSURF ms_per_frame="))
      ms = std::atof(at + std::strlen("SUBSURF ms_per_frame="));
  if (::pclose(child) != 0) return std::nullopt;
  return ms;
}

}  // namespace squashpose::bench
