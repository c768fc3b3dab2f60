#include "viewer/core/stats_line.h"

#include <cstdio>

namespace squashpose::viewer {

std::vector<std::string> statsParts(FrameView& s, const ViewOptions& view, const FrameStats& stats) {
  const FrameOutput& shown = view.comparison == Comparison::Without ? s.undeformed() : s.output();
  char buf[128];
  std::vector<std::string> parts;
  std::snprintf(buf, sizeof buf, "evaluate %.2f ms + upload %.3f ms", stats.evaluateMs, stats.uploadMs);
  parts.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "%d vertices (level %d%s)", s.refiner().outputVertexCount(), s.shownLevel(),
                s.display().limit ? ", limit" : "");
  parts.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "volume %.1f%%", 100.0 * shown.volumeRatio);
  parts.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "%.0f fps", stats.fps);
  parts.emplace_back(buf);
  return parts;
}

std::vector<std::string> wrapParts(const std::vector<std::string>& parts, const std::string& separator, double width,
                                   const std::function<double(const std::string&)>& textWidth) {
  std::vector<std::string> lines;
  for (const std::string& part : parts) {
    if (!lines.empty() && textWidth(lines.back() + separator + part) <= width)
      lines.back() += separator + part;
    else
      lines.push_back(part);
  }
  return lines;
}

}  // namespace squashpose::viewer
