#pragma once
// The sidebar's Layers panel: the layers in the order their deltas add, each
// enabled or not; the active one is clicked. Add (choosing the carrier: the
// cage, or a lattice with its points, padding and basis), remove, rename and
// move up or down. Every edit goes through the Document (one undo step each),
// and the shot's warnings are listed under the layers.
#include <string>

#include "viewer/app/widget_hooks.h"
#include "viewer/core/document.h"
#include "viewer/core/sculpt.h"

namespace squashpose::viewer {

class LayersPanel {
 public:
  void draw(Document& doc, Sculpt& sculpt, WidgetHooks* hooks);

 private:
  void layerRows(Document& doc, Sculpt& sculpt, WidgetHooks* hooks);
  void activeLayerRow(Document& doc, Sculpt& sculpt, WidgetHooks* hooks);
  void newLayerPopup(Document& doc, WidgetHooks* hooks);
  void warnings(const Document& doc);

  Document::NewLayer newLayer_;
  char newName_[128] = {};
  char rename_[128] = {};
  std::string renameFor_;  ///< the layer name rename_ was filled from
  int renameLayer_ = -1;
};

}  // namespace squashpose::viewer
