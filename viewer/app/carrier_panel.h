#pragma once
// The sidebar's Carrier section: the active layer's carrier (the cage, or a
// lattice with its points, padding and basis), locked while sculpted
// instances hold deltas on it.
#include "viewer/core/document.h"

namespace squashpose::viewer {

class CarrierPanel {
 public:
  void draw(Document& doc, int layer);
};

}  // namespace squashpose::viewer
