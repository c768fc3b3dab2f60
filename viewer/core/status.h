#pragma once
// The line the viewer shows the artist: the last error (load, compile, save,
// refused edit; it stays until dismissed or replaced) and the last
// informational message ("stored pose-10", "saved ball.json"). One per
// Session, written by its Document, FrameView and Sculpt alike.
#include <string>

namespace squashpose::viewer {

struct Status {
  std::string error;    ///< empty when none
  std::string message;  ///< empty when none
};

}  // namespace squashpose::viewer
