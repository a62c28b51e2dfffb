#pragma once
// How the viewer draws the document: display choices, not edits (kept in QSettings, not on
// the undo stack).

namespace chaoreo {

struct ViewOptions {
  bool onionSkins = false;
  int onionCount = 5;     // ghosts on each side of the current frame
  int onionStep = 10;     // frames between ghosts
  bool showTrail = true;  // the root's path over the play range, drawn on the floor
  // The camera slides with the dancer over the floor, so she stays in view as she travels
  // (on by default: a dancer expects it; turning it off is remembered).
  bool followRoot = true;
  bool sideBySide = true;  // a compared clip stands beside the active one, not in its space
  bool showGrid = true;
  bool showShadows = true;
  bool operator==(const ViewOptions&) const = default;
};

}  // namespace chaoreo
