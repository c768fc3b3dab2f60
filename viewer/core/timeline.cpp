#include "viewer/core/timeline.h"

#include <algorithm>
#include <cmath>

namespace squashpose::viewer {

void Timeline::setRange(int first, int last, double fps) {
  first_ = first;
  last_ = std::max(first, last);
  fps_ = fps > 0 ? fps : 24.0;
  frame_ = std::clamp(frame_, first_, last_);
  accumulated_ = 0.0;
}

bool Timeline::setFrame(int frame) {
  const int f = std::clamp(frame, first_, last_);
  const bool changed = f != frame_;
  frame_ = f;
  return changed;
}

bool Timeline::step(int frames) {
  stop();
  return setFrame(frame_ + frames);
}

void Timeline::togglePlay() {
  playing_ = !playing_;
  accumulated_ = 0.0;
}

void Timeline::stop() {
  playing_ = false;
  accumulated_ = 0.0;
}

bool Timeline::tick(double seconds) {
  if (!playing_ || !(seconds > 0)) return false;
  accumulated_ += seconds;
  const double period = 1.0 / fps_;
  const auto advance = static_cast<long long>(std::floor(accumulated_ / period));
  if (advance <= 0) return false;
  accumulated_ -= static_cast<double>(advance) * period;
  const long long span = last_ - first_ + 1;
  const int next = first_ + static_cast<int>((frame_ - first_ + advance) % span);
  const bool changed = next != frame_;
  frame_ = next;
  return changed;
}

int Timeline::nextOf(std::span<const int> frames) const {
  int best = frame_;
  for (int f : frames)
    if (f > frame_ && (best == frame_ || f < best)) best = f;
  return best;
}

int Timeline::previousOf(std::span<const int> frames) const {
  int best = frame_;
  for (int f : frames)
    if (f < frame_ && (best == frame_ || f > best)) best = f;
  return best;
}

}  // namespace squashpose::viewer
