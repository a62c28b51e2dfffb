#pragma once
// Docks whose content is taller or wider than the room they get scroll instead of making the
// main window bigger: with every panel's full minimum the window could not be smaller than
// 1225x1002 and did not fit a 1366x768 laptop.

class QMainWindow;

namespace chaoreo {

// Puts the content of every dock of `window` that does not scroll itself (a QAbstractScrollArea)
// into a frameless QScrollArea that resizes it.
void letDocksScroll(QMainWindow* window);

}  // namespace chaoreo
