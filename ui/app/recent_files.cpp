#include "ui/app/recent_files.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QMenu>

namespace chaoreo {
namespace {
constexpr int kMaxRecentFiles = 10;
QString tr(const char* text) {
  return QCoreApplication::translate("RecentFiles", text);
}
}  // namespace

RecentFiles::RecentFiles(QMenu* menu, std::function<void(const QString&)> open)
    : menu_(menu), open_(std::move(open)) {
  rebuildMenu();
}

void RecentFiles::setPaths(QStringList paths) {
  while (paths.size() > kMaxRecentFiles) paths.removeLast();
  paths_ = std::move(paths);
  rebuildMenu();
}

void RecentFiles::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList paths = paths_;
  paths.removeAll(absolute);
  paths.prepend(absolute);
  setPaths(std::move(paths));
}

void RecentFiles::rebuildMenu() {
  if (!menu_) return;
  menu_->clear();
  for (int i = 0; i < paths_.size(); ++i) {
    const QString path = paths_[i];
    QAction* action =
        menu_->addAction(QString("&%1  %2").arg(i + 1).arg(QFileInfo(path).fileName()), menu_,
                         [this, path] { open_(path); });
    action->setToolTip(path);
  }
  if (paths_.isEmpty()) menu_->addAction(tr("(none)"))->setEnabled(false);
  menu_->addSeparator();
  menu_->addAction(tr("Clear List"), menu_, [this] { setPaths({}); })
      ->setEnabled(!paths_.isEmpty());
}

}  // namespace chaoreo
