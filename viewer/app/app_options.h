#pragma once
// Command line of squashpose-viewer.
#include <optional>
#include <string>

namespace squashpose::viewer {

struct AppOptions {
  std::string scenePath;                  ///< may be empty: start with no scene
  std::optional<std::string> screenshot;  ///< render one frame to this PNG and exit
  std::optional<int> frame;               ///< frame to show first
  int width = 1280, height = 800;         ///< window / capture size
  bool ui = true;                         ///< false: the 3D viewport only (--no-ui)
  bool testHooks = false;                 ///< print state lines for scripted tests
  std::optional<int> stopInSave;          ///< SIGSTOP at this step of the Ctrl+S saves
                                          ///< (StagingStep order, counted from 0 over them
                                          ///< all), for tests that kill a save there
  int samples = -1;                       ///< multisampling; 0 = off; -1 = auto (4, but off
                                          ///< when interactive on a software renderer)
  std::optional<int> level;               ///< display level override
  bool ghosts = false;                    ///< start with ghosts shown
  bool sideBySide = false;                ///< start in side-by-side comparison
};

/// Parses argv. Returns an error message, or "" (and fills options). "--help"
/// returns "help", "--version" returns "version".
std::string parseAppOptions(int argc, char** argv, AppOptions& options);
const char* appUsage();

}  // namespace squashpose::viewer
