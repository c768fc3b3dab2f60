// Loading a per-vertex sequence from files; kept apart from per_vertex.cpp so
// that evaluating a rig does not pull in the cage file readers.
#include "scene/per_vertex_files.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cage/cage_io.h"
#include "base/error.h"
#include "base/memory_limit.h"

namespace squashpose::scene {

std::string formatFramePath(const std::string& pattern, int frame) {
  std::string out;
  int fields = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      out += pattern[i];
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    // %[0][width]d
    std::size_t j = i + 1;
    bool zero = j < pattern.size() && pattern[j] == '0';
    if (zero) ++j;
    // A frame number has at most 11 characters; wider fields only pad.
    constexpr int kMaxWidth = 32;
    int width = 0;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9') {
      width = std::min(width * 10 + (pattern[j++] - '0'), 1000);
    }
    if (j >= pattern.size() || pattern[j] != 'd')
      throw InputError("per-vertex pattern \"" + pattern + "\": only %d or %0Nd may stand for the frame number");
    if (width > kMaxWidth)
      throw InputError("per-vertex pattern \"" + pattern + "\": field width " +
                       (width >= 1000 ? std::string("1000 or more") : std::to_string(width)) +
                       " is over the limit of " + std::to_string(kMaxWidth));
    char buf[kMaxWidth + 16];
    std::snprintf(buf, sizeof buf, zero ? "%0*d" : "%*d", width, frame);
    out += buf;
    ++fields;
    i = j;
  }
  if (fields != 1)
    throw InputError("per-vertex pattern \"" + pattern +
                     "\": needs exactly one frame field "
                     "such as %04d, found " +
                     std::to_string(fields));
  return out;
}

PerVertexAnimation loadPerVertexSequence(const std::string& pattern, int firstFrame, int lastFrame,
                                         const cage::Cage& cage, const std::string& sceneDir) {
  if (lastFrame < firstFrame)
    throw InputError("per-vertex pattern \"" + pattern + "\": last frame " + std::to_string(lastFrame) +
                     " is before first frame " + std::to_string(firstFrame));
  const auto frames = static_cast<std::uint64_t>(lastFrame) - static_cast<std::uint64_t>(firstFrame) + 1;
  checkMemoryEstimate("a per-vertex sequence of " + std::to_string(frames) + " frames of " +
                          std::to_string(cage.vertexCount()) + " vertices",
                      saturatingMulAdd(frames, static_cast<std::uint64_t>(cage.vertexCount()) * 3 * sizeof(double)));
  PerVertexAnimation anim;
  anim.pattern = pattern;
  anim.firstFrame = firstFrame;
  anim.positions.reserve(static_cast<std::size_t>(lastFrame - firstFrame + 1));
  for (int f = firstFrame; f <= lastFrame; ++f) {
    std::filesystem::path p(formatFramePath(pattern, f));
    if (p.is_relative() && !sceneDir.empty()) p = std::filesystem::path(sceneDir) / p;
    const std::string file = p.string();
    cage::Cage frame = cage::loadCage(file);
    if (frame.vertexCount() != cage.vertexCount())
      throw InputError(file + ": " + std::to_string(frame.vertexCount()) + " vertices, the cage has " +
                       std::to_string(cage.vertexCount()) +
                       " (every frame must have the cage's vertices in the cage's order)");
    if (frame.faceVertexCounts != cage.faceVertexCounts || frame.faceVertexIndices != cage.faceVertexIndices) {
      std::size_t face = 0, offset = 0;
      const std::size_t nf = std::min(frame.faceVertexCounts.size(), cage.faceVertexCounts.size());
      for (; face < nf; ++face) {
        const int n = cage.faceVertexCounts[face];
        if (frame.faceVertexCounts[face] != n) break;
        bool same = true;
        for (int k = 0; k < n; ++k)
          same = same && frame.faceVertexIndices[offset + k] == cage.faceVertexIndices[offset + k];
        if (!same) break;
        offset += static_cast<std::size_t>(n);
      }
      throw InputError(file + ": face " + std::to_string(face + 1) +
                       " differs from the cage's (topology must match the cage)");
    }
    anim.positions.push_back(std::move(frame.restPositions));
  }
  return anim;
}

}  // namespace squashpose::scene
