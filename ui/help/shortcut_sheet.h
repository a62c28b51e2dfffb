#pragma once
// Help > Keyboard Shortcuts: every command of the menu bar that has a key, read from the menus
// themselves (so the sheet never disagrees with them), and the 3D view's mouse and key gestures,
// which are not menu commands.

#include <QDialog>
#include <QString>
#include <vector>

class QMenuBar;
class QLineEdit;
class QTreeWidget;

namespace chaoreo {

struct ShortcutRow {
  QString place;    // the top menu ("File", "View"), or "3D view" for a gesture
  QString command;  // the menu text without its mnemonic "&", "Camera › Front View" in a submenu
  QString keys;     // every key of the command, e.g. "Ctrl+1, Num+1"
};

// The menu bar's commands with a key, in menu order, submenus included.
std::vector<ShortcutRow> menuShortcuts(const QMenuBar& bar);
// What the mouse and the keys do in the 3D view (ViewerWidget's own event handling).
std::vector<ShortcutRow> viewerGestures();

class ShortcutSheet : public QDialog {
  Q_OBJECT
 public:
  ShortcutSheet(const QMenuBar& bar, QWidget* parent = nullptr);
  QTreeWidget* tree() const { return tree_; }
  QLineEdit* filter() const { return filter_; }

 private:
  void applyFilter(const QString& text);

  QLineEdit* filter_ = nullptr;
  QTreeWidget* tree_ = nullptr;
};

}  // namespace chaoreo
