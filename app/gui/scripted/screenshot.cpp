// `chaoreo --screenshot OUT.png [--frame N] [--size WxH] [FILE...]`: a picture of the window.
#include <QApplication>
#include <QPixmap>
#include <QTextStream>

#include "app/gui/scripted/scripted_run.h"
#include "app/gui/scripted/window_script.h"
#include "core/motion/skeleton.h"
#include "ui/graph/transition_graph_dock.h"
#include "ui/viewer/viewer_widget.h"
#include "ui/vocabulary/vocabulary_dock.h"
#include "ui/workflow/attractor_dock.h"
#include "ui/workflow/grammar_dock.h"
#include "ui/workflow/variation_inspector_dock.h"
#include "ui/workflow/variation_track_dock.h"

namespace chaoreo {

namespace {

// The view's pixels as the screen shows them. Blended parts (grid, shadows, trail) leave the
// framebuffer's alpha below 1, but the window is opaque: the colour channels are the picture.
QImage opaqueView(MainWindow& window) {
  QImage view = window.viewer()->grabFramebuffer();
  const QImage::Format format = view.format();
  if (format == QImage::Format_RGBA8888 || format == QImage::Format_RGBA8888_Premultiplied) {
    view.reinterpretAsFormat(QImage::Format_RGBX8888);
  } else if (format == QImage::Format_ARGB32 || format == QImage::Format_ARGB32_Premultiplied) {
    view.reinterpretAsFormat(QImage::Format_RGB32);
  }
  return view;
}

}  // namespace

int runScreenshot(const ScriptedRunOptions& options) {
  QTextStream out(stdout);
  QTextStream err(stderr);
  MainWindow window(MainWindow::Options{.useSettings = false});
  window.resize(options.size);
  window.show();
  if (!openForScript(window, options)) return 1;
  if (options.viewOnly && !sizeViewerForScript(window, options.size)) {
    err << "screenshot: the 3D view could not be made " << options.size.width() << "x"
        << options.size.height() << " (it is " << window.viewer()->width() << "x"
        << window.viewer()->height() << ")\n";
    return 1;
  }
  if (options.workflowSmooth >= 0 && !runWorkflowForScript(window, options.workflowSmooth))
    return 1;
  window.document()->setCurrentFrame(options.frame);
  waitForPaint(window);
  window.viewer()->frameCharacters();  // the dancer may have travelled since frame 0
  if (!options.camera.isEmpty()) {
    const EditorActions& a = window.actions();
    QAction* view = options.camera == "front"      ? a.viewFront
                    : options.camera == "side"     ? a.viewSide
                    : options.camera == "top"      ? a.viewTop
                    : options.camera == "audience" ? a.viewAudience
                                                   : nullptr;
    if (!view) {
      err << "screenshot: --camera wants front, side, top or audience, got '" << options.camera
          << "'\n";
      return 1;
    }
    view->trigger();
  }
  if (options.selectJoint) {
    const Clip& clip = *window.document()->activeClip()->clip;
    for (const char* name : {"head", "Head"}) {
      if (auto joint = clip.skeleton.findJoint(name)) {
        window.viewer()->select({0, *joint});
        break;
      }
    }
  }
  // Let the layout settle and the viewer draw the final state before grabbing.
  for (int i = 0; i < 3; ++i) waitForPaint(window);
  QWidget* shown = &window;
  if (!options.panel.isEmpty()) {
    const QString name = options.panel.toLower();
    QDockWidget* dock = name == "attractor" ? static_cast<QDockWidget*>(window.attractorDock())
                        : name == "variation"
                            ? static_cast<QDockWidget*>(window.variationInspector())
                        : name == "grammar" ? static_cast<QDockWidget*>(window.grammarDock())
                        : name == "track"   ? static_cast<QDockWidget*>(window.variationTrackDock())
                        : name == "graph"   ? static_cast<QDockWidget*>(window.graphDock())
                        : name == "vocabulary" ? static_cast<QDockWidget*>(window.vocabularyDock())
                                               : nullptr;
    if (!dock) {
      err << "screenshot: --panel wants attractor, variation, grammar, graph, vocabulary or "
             "track\n";
      return 1;
    }
    // Floated and enlarged, so the panel's picture is readable on its own.
    dock->setFloating(true);
    dock->resize(760, 640);
    dock->show();
    dock->raise();
    for (int i = 0; i < 3; ++i) waitForPaint(window);
    QApplication::processEvents();
    shown = dock;
  }
  // --view-only: the 3D view alone, as render-video draws its frames (plus the heads-up text).
  const QPixmap picture = options.viewOnly ? QPixmap::fromImage(opaqueView(window)) : shown->grab();
  if (picture.isNull() || !picture.save(options.output)) {
    err << "screenshot: could not write " << options.output << "\n";
    return 1;
  }
  out << "screenshot: " << options.output << " (" << picture.width() << "×" << picture.height()
      << ", frame " << window.document()->currentFrame() << ")\n";
  return 0;
}

}  // namespace chaoreo
