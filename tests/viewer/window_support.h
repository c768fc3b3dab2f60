#pragma once
// Helpers for the tests that drive the real squashpose-viewer under Xvfb:
// running it (tests/support/process.h), reading its PNGs, talking to it with
// xdotool.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.h"

namespace window {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // 3 bytes per pixel, top row first
  const unsigned char* at(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

/// Reads a PNG (defined in window_support.cpp with stb_image).
bool readPng(const std::string& path, Image& out);

/// Runs a command through the shell; returns its exit status (or -1).
inline int run(const std::string& command) { return squashpose::test::runShell(command); }

/// Output of a command (xdotool search).
inline std::string capture(const std::string& command) { return squashpose::test::shellOutput(command); }

/// The surface of a clay-coloured object on the viewer's grey background:
/// warm pixels (red well above green, green above blue), which excludes the grey
/// grid, the red X axis, the cyan path, the white cage wire and the green marks.
inline bool isSurface(const unsigned char* p) {
  const int r = p[0], g = p[1], b = p[2];
  // Green clearly above blue tells the clay from the red axis blended into the grey.
  return r > 50 && r - b > 30 && g > r * 45 / 100 && g < r * 88 / 100 && (g - b) * 100 > r * 8;
}

struct SurfaceStats {
  long count = 0;
  int minX = 1 << 30, minY = 1 << 30, maxX = -1, maxY = -1;
  double cx = 0, cy = 0;
  int width() const { return maxX - minX + 1; }
  int height() const { return maxY - minY + 1; }
};

inline SurfaceStats surfaceStats(const Image& im) {
  SurfaceStats s;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (isSurface(im.at(x, y))) {
        ++s.count;
        s.cx += x;
        s.cy += y;
        s.minX = std::min(s.minX, x), s.maxX = std::max(s.maxX, x);
        s.minY = std::min(s.minY, y), s.maxY = std::max(s.maxY, y);
      }
  if (s.count) s.cx /= s.count, s.cy /= s.count;
  return s;
}

/// Standard deviation of the luminance: ~0 for a blank image.
inline double luminanceSpread(const Image& im) {
  double sum = 0, sum2 = 0;
  const std::size_t n = static_cast<std::size_t>(im.width) * im.height;
  for (std::size_t i = 0; i < n; ++i) {
    const double l = 0.3 * im.rgb[3 * i] + 0.59 * im.rgb[3 * i + 1] + 0.11 * im.rgb[3 * i + 2];
    sum += l;
    sum2 += l * l;
  }
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

/// A widget's rectangle in window pixels, from a `widget NAME x y w h` hook line.
struct WidgetRect {
  int x = 0, y = 0, w = 0, h = 0;
  int centreX() const { return x + w / 2; }
  int centreY() const { return y + h / 2; }
};

/// A running viewer whose stdout (the --test-hooks lines) is read line by line.
class ViewerProcess {
 public:
  bool start(const std::vector<std::string>& args) { return child_.start(args); }

  /// Waits for a state line containing every one of `needles`; returns it, or "" on timeout.
  /// Only the newest line counts: each line describes the whole state.
  /// `absent`: strings the line must not contain.
  std::string waitFor(const std::vector<std::string>& needles, double seconds = 20.0,
                      const std::vector<std::string>& absent = {}) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      while (readSome(0)) {
      }
      if (!lines_.empty()) {
        bool all = true;
        for (const std::string& n : needles) all = all && lines_.back().find(n) != std::string::npos;
        for (const std::string& n : absent) all = all && lines_.back().find(n) == std::string::npos;
        if (all) return lines_.back();
      }
      const auto left = std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count();
      if (left <= 0 || !readSome(static_cast<int>(left * 1000) + 1)) {
        if (std::chrono::steady_clock::now() >= end) return {};
      }
    }
  }
  /// Where the widget NAME is drawn now (visible in its window), waiting up to
  /// `seconds` for it to appear; nullopt if it does not.
  std::optional<WidgetRect> widget(const std::string& name, double seconds = 5.0) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      while (readSome(0)) {
      }
      const auto found = widgets_.find(name);
      if (found != widgets_.end()) return found->second;
      if (std::chrono::steady_clock::now() >= end) return std::nullopt;
      readSome(50);
    }
  }
  pid_t pid() const { return child_.pid(); }
  /// True once the process is stopped (SIGSTOP), within `seconds`.
  bool waitStopped(double seconds) const {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      // /proc/PID/stat: "PID (NAME) STATE ...", STATE 'T' when stopped.
      const std::string stat = capture("cat /proc/" + std::to_string(child_.pid()) + "/stat 2>/dev/null");
      const std::size_t close = stat.rfind(')');
      if (close != std::string::npos && close + 2 < stat.size() && stat[close + 2] == 'T') return true;
      usleep(20000);
    }
    return false;
  }
  const std::string& last() const {
    static const std::string none;
    return lines_.empty() ? none : lines_.back();
  }
  /// Waits for the process to exit; returns its exit code, or -1 on timeout.
  int waitExit(double seconds) { return child_.waitExit(seconds); }

 private:
  // Reads what is available within timeoutMs; false if nothing came.
  bool readSome(int timeoutMs) {
    if (!child_.readSome(timeoutMs, pending_)) return false;
    std::size_t nl;
    while ((nl = pending_.find('\n')) != std::string::npos) {
      // Only the hook lines: anything else a library prints is not state.
      if (pending_.compare(0, 6, "state ") == 0) lines_.push_back(pending_.substr(0, nl));
      if (pending_.compare(0, 7, "widget ") == 0) readWidget(pending_.substr(7, nl - 7));
      pending_.erase(0, nl + 1);
    }
    return true;
  }

  // "NAME x y w h" or "NAME -".
  void readWidget(const std::string& line) {
    std::istringstream in(line);
    std::string name, first;
    in >> name >> first;
    if (first == "-") {
      widgets_.erase(name);
      return;
    }
    WidgetRect r;
    r.x = std::stoi(first);
    in >> r.y >> r.w >> r.h;
    widgets_[name] = r;
  }

  squashpose::test::ChildProcess child_;
  std::map<std::string, WidgetRect> widgets_;
  std::string pending_;
  std::vector<std::string> lines_;
};

/// The value of `key=` in a state line ("frame=40" -> "40").
inline std::string field(const std::string& line, const std::string& key) {
  const std::size_t at = line.find(" " + key + "=");
  if (at == std::string::npos) return {};
  const std::size_t start = at + key.size() + 2;
  return line.substr(start, line.find(' ', start) - start);
}

}  // namespace window
