#pragma once
// Helpers shared by the scripted runs that drive a real main window.

#include <QStringList>

#include "app/gui/scripted/scripted_run.h"
#include "ui/main_window.h"

namespace chaoreo {

// Opens `options.files` (or the demo clips) and waits for them; applies the display options.
// With `options.demo` and no files, runs the demo's tour instead and waits until it is ready
// (the variation shown, its jarring transitions selected). Returns false, after printing why,
// when nothing could be opened or the tour stopped.
bool openForScript(MainWindow& window, const ScriptedRunOptions& options);

// The workflow as a dancer runs it: train the grammar on the marked clips, generate a variation
// of the shown clip, select its jarring transitions and smooth (then accept) the first
// `smoothCount` of them; after the demo's tour, which trained and generated already, only the
// smoothing. Returns false, after printing why, when a step fails.
bool runWorkflowForScript(MainWindow& window, int smoothCount);

// Hides the docks and grows or shrinks the window until its 3D view has exactly `size`
// pixels. False when the window cannot get there (the screen is too small).
bool sizeViewerForScript(MainWindow& window, const QSize& size);

// Runs the event loop until the viewer has drawn at least once more (or `timeoutMs` passes).
bool waitForPaint(MainWindow& window, int timeoutMs = 5000);

}  // namespace chaoreo
