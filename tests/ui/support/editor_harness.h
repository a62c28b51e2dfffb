#pragma once
// What the editor's QTests do again and again: show the window, open takes the way a user
// does, wait for the viewer to draw, and keep settings and autosaves out of the user's own
// folders. The waits return whether they succeeded, so the caller's QVERIFY stops the test
// where it failed (a QTRY_ macro inside a void helper only returns from the helper).

#include <QByteArray>
#include <QCoreApplication>
#include <QSettings>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QTest>
#include <string>

#include "tests/support/corpus.h"
#include "ui/document/async_clip_loader.h"
#include "ui/main_window.h"
#include "ui/viewer/viewer_widget.h"

namespace chaoreo::testing {

// A take of the shared CMU salsa corpus, e.g. "60_10_scaled.bvh".
inline QString salsaTake(const char* file = "60_01_scaled.bvh") {
  return QString::fromStdString(corpusFile(std::string("cmu-salsa-beemsoft/") + file).string());
}

// Shows `window` at the size the tests' pixel checks assume and waits until it is on screen;
// with `active`, also until it has the keyboard focus (shortcut tests need it).
[[nodiscard]] inline bool showEditor(MainWindow& window, bool active = false) {
  window.resize(1400, 900);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) return false;
  if (!active) return true;
  window.activateWindow();
  return QTest::qWaitForWindowActive(&window);
}

// Opens files as the user does (the loader reads them off the GUI thread) and waits until the
// loader is done and its results are in the document.
[[nodiscard]] inline bool openAndWait(MainWindow& window, const QStringList& paths,
                                      int timeoutMs = 30000) {
  window.openFiles(paths);
  const bool done = QTest::qWaitFor([&] { return !window.loader()->isBusy(); }, timeoutMs);
  QCoreApplication::processEvents();
  return done;
}

// Runs until the viewer has drawn the current frame (QOpenGLWidget paints asynchronously).
[[nodiscard]] inline bool viewerPainted(MainWindow& window) {
  const int before = window.viewer()->paintCount();
  window.viewer()->redraw();
  return QTest::qWaitFor([&] { return window.viewer()->paintCount() > before; }, 5000);
}

// For the test's life, QSettings read and write an INI file in a throw-away folder under the
// name `application`, never the user's own settings.
class ScratchSettings {
 public:
  explicit ScratchSettings(const char* application) {
    QCoreApplication::setOrganizationName("ChaoreoTests");
    QCoreApplication::setApplicationName(application);
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_.path());
  }
  bool isValid() const { return dir_.isValid(); }
  QString path() const { return dir_.path(); }
  // A path in the same throw-away folder, for the test's own files.
  QString filePath(const QString& name) const { return dir_.filePath(name); }

 private:
  QTemporaryDir dir_;
};

// For the test's life, autosaves go to a throw-away XDG_STATE_HOME; the old value comes back.
class ScratchStateHome {
 public:
  ScratchStateHome() : old_(qgetenv("XDG_STATE_HOME")) {
    qputenv("XDG_STATE_HOME", dir_.filePath("state").toLocal8Bit());
  }
  ~ScratchStateHome() { qputenv("XDG_STATE_HOME", old_); }
  ScratchStateHome(const ScratchStateHome&) = delete;
  ScratchStateHome& operator=(const ScratchStateHome&) = delete;
  bool isValid() const { return dir_.isValid(); }
  // A path in the same throw-away folder, for the test's own files.
  QString filePath(const QString& name) const { return dir_.filePath(name); }

 private:
  QTemporaryDir dir_;
  QByteArray old_;
};

}  // namespace chaoreo::testing
