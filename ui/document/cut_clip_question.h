#pragma once
// A BVH file cut inside a frame (a copy or download that stopped short) is read as its
// complete frames (ClipLoadOptions::keepCompleteFrames); before such a clip joins the
// document, the user is asked, with what the reader found: the file, the line and how many
// frames were kept of how many declared.

#include <QWidget>
#include <functional>

#include "ui/document/loaded_clip.h"

namespace chaoreo {

// Shows the question window-modal without blocking (the editor keeps running behind it, and a
// test can answer it): `open` runs when the user chooses to open the complete frames,
// `decline` when not.
void askToOpenCutClip(QWidget* parent, const LoadedClip& clip, std::function<void()> open,
                      std::function<void()> decline);

}  // namespace chaoreo
