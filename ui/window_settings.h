#pragma once
// What the editor remembers between runs (QSettings): the window's geometry and dock layout,
// the recent files, the viewer's display options, playback speed and loop, and the
// timeline's counts and tempo. Scripted runs and tests do not use it (MainWindow::Options).

namespace chaoreo {

class MainWindow;

void saveWindowSettings(MainWindow& window);
void restoreWindowSettings(MainWindow& window);

}  // namespace chaoreo
