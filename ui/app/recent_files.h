#pragma once
// File → Open Recent: the last ten files opened, newest first, listed in a menu whose entries
// open them again. The list itself is saved with the window's settings (window_settings.h).

#include <QStringList>
#include <functional>

class QMenu;

namespace chaoreo {

class RecentFiles {
 public:
  // `menu` shows the list; picking an entry calls `open` with its path.
  RecentFiles(QMenu* menu, std::function<void(const QString&)> open);

  const QStringList& paths() const { return paths_; }
  // Replaces the list (paths as given; at most ten are kept).
  void setPaths(QStringList paths);
  // Puts `path` (made absolute) first.
  void add(const QString& path);

 private:
  void rebuildMenu();

  QMenu* menu_;
  std::function<void(const QString&)> open_;
  QStringList paths_;
};

}  // namespace chaoreo
