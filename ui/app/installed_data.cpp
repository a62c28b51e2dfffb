#include "ui/app/installed_data.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStringList>

namespace chaoreo {

QString findInstalledData(const QString& fromExecutable, const QString& inSourceTree,
                          const QString& marker) {
  QStringList folders;
  if (QCoreApplication::instance()) {
    folders << QDir(QCoreApplication::applicationDirPath()).absoluteFilePath(fromExecutable);
  }
  folders << inSourceTree;
  for (const QString& folder : folders) {
    if (QFileInfo::exists(folder + "/" + marker)) return QDir::cleanPath(folder);
  }
  return {};
}

}  // namespace chaoreo
