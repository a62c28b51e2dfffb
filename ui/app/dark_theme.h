#pragma once
// The editor's look: Qt's Fusion style with a dark, low-contrast palette like the animation
// tools dancers' studios use, and a few style-sheet touches (docks, toolbar, tables).

class QApplication;

namespace chaoreo {

void applyDarkTheme(QApplication& application);

}  // namespace chaoreo
