#include "ui/window_settings.h"

#include <QSettings>

#include "ui/main_window.h"
#include "ui/playback/playback_controller.h"
#include "ui/timeline/timeline_dock.h"
#include "ui/timeline/timeline_ruler.h"
#include "ui/viewer/viewer_widget.h"

namespace chaoreo {
namespace {
// Not "view/followRoot": every earlier editor wrote that key as false at each quit, its
// default then, not a choice; reading it would keep the camera still for all of them.
constexpr const char* kFollowKey = "view/followDancer";
}  // namespace

void saveWindowSettings(MainWindow& window) {
  QSettings settings;
  settings.setValue("window/geometry", window.saveGeometry());
  settings.setValue("window/state", window.saveState());
  settings.setValue("recentFiles", window.recentFiles());
  const ViewOptions& view = window.viewer()->options();
  settings.setValue("view/onionSkins", view.onionSkins);
  settings.setValue("view/onionCount", view.onionCount);
  settings.setValue("view/onionStep", view.onionStep);
  settings.setValue("view/showTrail", view.showTrail);
  settings.setValue(kFollowKey, view.followRoot);
  settings.setValue("view/sideBySide", view.sideBySide);
  settings.setValue("view/showGrid", view.showGrid);
  settings.setValue("view/showShadows", view.showShadows);
  settings.setValue("playback/speed", window.playback()->speed());
  settings.setValue("playback/loop", window.playback()->loops());
  settings.setValue("timeline/counts", window.timeline()->ruler()->showsCounts());
  settings.setValue("timeline/tempo", window.timeline()->ruler()->tempo());
  settings.sync();
}

void restoreWindowSettings(MainWindow& window) {
  QSettings settings;
  window.restoreGeometry(settings.value("window/geometry").toByteArray());
  window.restoreState(settings.value("window/state").toByteArray());
  window.setRecentFiles(settings.value("recentFiles").toStringList());
  ViewOptions view;
  view.onionSkins = settings.value("view/onionSkins", view.onionSkins).toBool();
  view.onionCount = settings.value("view/onionCount", view.onionCount).toInt();
  view.onionStep = settings.value("view/onionStep", view.onionStep).toInt();
  view.showTrail = settings.value("view/showTrail", view.showTrail).toBool();
  view.followRoot = settings.value(kFollowKey, view.followRoot).toBool();
  view.sideBySide = settings.value("view/sideBySide", view.sideBySide).toBool();
  view.showGrid = settings.value("view/showGrid", view.showGrid).toBool();
  view.showShadows = settings.value("view/showShadows", view.showShadows).toBool();
  window.viewer()->setOptions(view);
  window.playback()->setSpeed(settings.value("playback/speed", 1.0).toDouble());
  window.actions().loop->setChecked(settings.value("playback/loop", true).toBool());
  window.timeline()->ruler()->setTempo(settings.value("timeline/tempo", 120.0).toDouble());
  window.timeline()->ruler()->setShowCounts(settings.value("timeline/counts", false).toBool());
}

}  // namespace chaoreo
