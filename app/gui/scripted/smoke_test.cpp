// `chaoreo --smoke-test [FILE...]`: the whole editor, headless-ish, end to end.
#include <QApplication>
#include <QElapsedTimer>
#include <QTextStream>
#include <QThread>

#include "app/gui/scripted/scripted_run.h"
#include "app/gui/scripted/window_script.h"
#include "ui/viewer/viewer_widget.h"

namespace chaoreo {

int runSmokeTest(const ScriptedRunOptions& options) {
  QTextStream out(stdout);
  QTextStream err(stderr);
  MainWindow window(MainWindow::Options{.useSettings = false});
  window.resize(options.size);
  window.show();
  QString renderFailure;
  QObject::connect(window.viewer(), &ViewerWidget::renderFailed,
                   [&renderFailure](const QString& m) { renderFailure = m; });
  if (!openForScript(window, options)) {
    err << "smoke test: could not open the motion\n";
    return 1;
  }
  Document* document = window.document();
  const int frames = std::min(options.frames > 0 ? options.frames : 120, document->frameCount());
  int drawn = 0;
  for (int f = 0; f < frames; ++f) {
    document->setCurrentFrame(f);
    if (waitForPaint(window)) ++drawn;
  }
  // Real-time playback for half a second: the frame must move on.
  document->setCurrentFrame(0);
  window.playback()->play();
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < 500) {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(5);
  }
  window.playback()->pause();
  const int played = document->currentFrame();
  out << "smoke test: " << document->clipCount() << " clip(s), drew " << drawn << "/" << frames
      << " frames, playback reached frame " << played << " in 0.5 s on "
      << window.viewer()->rendererName() << "\n";
  if (!renderFailure.isEmpty()) {
    err << "smoke test: rendering failed: " << renderFailure << "\n";
    return 1;
  }
  if (drawn < frames || played <= 0) {
    err << "smoke test: the viewer did not draw every frame or playback did not advance\n";
    return 1;
  }
  window.close();
  return 0;
}

}  // namespace chaoreo
