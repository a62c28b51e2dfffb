#pragma once
// The widget a dock shows, set up the one way the editor's docks share: the dock gets its
// object name (saved window layouts find docks by it) and a body widget with a vertical layout
// and the given margins, already set as the dock's widget. The dock fills the layout.

#include <QMargins>

class QDockWidget;
class QVBoxLayout;

namespace chaoreo {

// Returns the body's layout; its parentWidget() is the body, the parent for the dock's parts.
QVBoxLayout* makeDockBody(QDockWidget* dock, const char* objectName,
                          const QMargins& margins = QMargins(4, 4, 4, 4));

}  // namespace chaoreo
