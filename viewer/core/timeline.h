#pragma once
// The shot's clock: current frame, playback at the scene's rate, stepping, and
// jumping between instance frames (Shift+←/→). Playback advances by wall-clock
// time, dropping frames when evaluation is slower than the scene rate, so the
// motion keeps its real speed.
#include <span>

namespace squashpose::viewer {

class Timeline {
 public:
  /// A range first..last (inclusive, last >= first) at `fps` (> 0).
  void setRange(int first, int last, double fps);
  int first() const { return first_; }
  int last() const { return last_; }
  double fps() const { return fps_; }

  int frame() const { return frame_; }
  /// Clamped to the range. Returns true if the frame changed.
  bool setFrame(int frame);
  bool step(int frames);  ///< ←/→: clamped, no wrap; stops playback

  bool playing() const { return playing_; }
  /// The scrub bar is being dragged (set by the UI each frame).
  void setScrubbing(bool scrubbing) { scrubbing_ = scrubbing; }
  /// Playing or scrubbing: the frame is changing under the user's eyes.
  bool moving() const { return playing_ || scrubbing_; }
  void togglePlay();
  void stop();
  /// Advances playback by `seconds` of wall time; loops at the end. Returns
  /// true if the frame changed.
  bool tick(double seconds);

  /// Nearest frame in `frames` strictly after / before the current one, or the
  /// current frame if there is none.
  int nextOf(std::span<const int> frames) const;
  int previousOf(std::span<const int> frames) const;

 private:
  int first_ = 1, last_ = 1, frame_ = 1;
  double fps_ = 24.0;
  bool playing_ = false;
  bool scrubbing_ = false;
  double accumulated_ = 0.0;
};

}  // namespace squashpose::viewer
