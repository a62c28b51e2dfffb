#pragma once
// Docks whose content is taller or wider than the room they get scroll instead of making the
// main window bigger: with every panel's full minimum the window could not be smaller than
// 1225x1002 and did not fit a 1366x768 laptop. The strips under the view (timeline, variation
// track) are the exception: a dancer uses them all the time, they are short, and a scrolled
// strip showed half a ruler (at 1366x768 the timeline got 68 of the 101 pixels it needs).

#include <vector>

class QDockWidget;
class QMainWindow;

namespace chaoreo {

// Puts the content of every dock of `window` that does not scroll itself (a QAbstractScrollArea)
// into a frameless QScrollArea that resizes it; the `strips` keep their content as it is, so
// the window always gives them their whole height.
void letDocksScroll(QMainWindow* window, const std::vector<QDockWidget*>& strips = {});

}  // namespace chaoreo
