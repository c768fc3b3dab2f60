#include "viewer/app/app_options.h"

#include <cstdio>
#include <limits>
#include <string_view>

#include "base/number_text.h"

namespace squashpose::viewer {

const char* appUsage() {
  return "usage: squashpose-viewer [SCENE.json | CAGE.obj|.off|.ply] [options]\n"
         "  --frame N             start at frame N\n"
         "  --screenshot OUT.png  render one frame (offscreen) to OUT.png and exit\n"
         "  --size WxH            window or capture size (default 1280x800)\n"
         "  --no-ui               capture/show the 3D viewport only\n"
         "  --level L             display level 0..5 for this session (default: the scene's viewport level)\n"
         "  --ghosts              show the ghosts of the nearest pose instances\n"
         "  --side-by-side        compare with and without the deformation\n"
         "  --samples N           multisampling (default 4; off when interactive on\n"
         "                        software GL such as llvmpipe; 0 = off)\n"
         "  --version             print the version and the commit it was built from\n"
         "  --test-hooks          print state lines on stdout for scripted tests\n"
         "  --test-stop-in-save N stop the process (SIGSTOP) at step N of the Ctrl+S saves\n"
         "                        (counted from 0 over them all), for tests that kill a save there\n";
}

std::string parseAppOptions(int argc, char** argv, AppOptions& o) {
  // Every number through the project's one grammar (base/number_text.h), as
  // the command's flags take them.
  auto intArg = [](std::string_view s, int* out) {
    const auto v = parseInteger(s, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
    if (!v) return false;
    *out = static_cast<int>(*v);
    return true;
  };
  auto sizeArg = [&](std::string_view s, int* w, int* h) {
    const std::size_t x = s.find('x');
    return x != std::string_view::npos && intArg(s.substr(0, x), w) && intArg(s.substr(x + 1), h);
  };
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--help" || a == "-h") return "help";
    if (a == "--version") return "version";
    if (a == "--screenshot") {
      const char* v = next();
      if (!v) return "--screenshot needs a file name";
      o.screenshot = v;
    } else if (a == "--frame") {
      const char* v = next();
      int f = 0;
      if (!v || !intArg(v, &f)) return "--frame needs an integer";
      o.frame = f;
    } else if (a == "--size") {
      const char* v = next();
      int w = 0, h = 0;
      if (!v || !sizeArg(v, &w, &h) || w < 64 || h < 64 || w > 8192 || h > 8192)
        return "--size needs WxH (64..8192), e.g. 1280x800";
      o.width = w;
      o.height = h;
    } else if (a == "--level") {
      const char* v = next();
      int l = 0;
      if (!v || !intArg(v, &l) || l < 0 || l > 5) return "--level needs 0..5";
      o.level = l;
    } else if (a == "--samples") {
      const char* v = next();
      int s = 0;
      if (!v || !intArg(v, &s) || s < 0 || s > 16) return "--samples needs 0..16";
      o.samples = s;
    } else if (a == "--no-ui") {
      o.ui = false;
    } else if (a == "--ghosts") {
      o.ghosts = true;
    } else if (a == "--side-by-side") {
      o.sideBySide = true;
    } else if (a == "--test-hooks") {
      o.testHooks = true;
    } else if (a == "--test-stop-in-save") {
      const char* v = next();
      int step = 0;
      if (!v || !intArg(v, &step) || step < 0) return "--test-stop-in-save needs a step 0, 1, ...";
      o.stopInSave = step;
    } else if (!a.empty() && a[0] == '-') {
      return "unknown option " + std::string(a) + " (see --help)";
    } else if (o.scenePath.empty()) {
      o.scenePath = a;
    } else {
      return "only one scene can be opened (got " + o.scenePath + " and " + std::string(a) + ")";
    }
  }
  return {};
}

}  // namespace squashpose::viewer
