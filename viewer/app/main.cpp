// squashpose-viewer: the authoring viewer. A thin shell: options, then the app.
#include <cstdio>

#include "base/version.h"
#include "subdiv/refiner.h"

#include "viewer/app/app_options.h"
#include "viewer/app/viewer_app.h"

int main(int argc, char** argv) {
  squashpose::viewer::AppOptions options;
  const std::string err = squashpose::viewer::parseAppOptions(argc, argv, options);
  if (err == "help") {
    std::fputs(squashpose::viewer::appUsage(), stdout);
    return 0;
  }
  if (err == "version") {
    std::printf("squashpose-viewer %s\n", squashpose::versionText().c_str());
    return 0;
  }
  if (!err.empty()) {
    std::fprintf(stderr, "squashpose-viewer: error: %s\n", err.c_str());
    return 2;
  }
  const std::string kernelProblem = squashpose::subdiv::kernelBuildRequestProblem();
  if (!kernelProblem.empty()) std::fprintf(stderr, "squashpose-viewer: warning: %s\n", kernelProblem.c_str());
  squashpose::viewer::ViewerApp app(options);
  return app.run();
}
