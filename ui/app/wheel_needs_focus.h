#pragma once
// Spin boxes and combo boxes in the docks take the mouse wheel only once the user has clicked
// or tabbed into them. Otherwise scrolling over a panel changes whatever field passes under the
// pointer (the Inspector's Ghosts went from 5 to 2 while scrolling, and the value was saved).

class QWidget;

namespace chaoreo {

// Gives every QAbstractSpinBox and QComboBox under `root` Qt::StrongFocus (no focus by wheel)
// and a filter that passes the wheel on to the parent (a scroll area scrolls) while the box
// has no focus.
void takeWheelOnlyWhenFocused(QWidget* root);

}  // namespace chaoreo
