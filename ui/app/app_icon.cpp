#include "ui/app/app_icon.h"

#include <QFile>

namespace chaoreo {

QIcon editorIcon(const QString& name) {
  const QString path = QStringLiteral(":/icons/") + name + QStringLiteral(".svg");
  return QFile::exists(path) ? QIcon(path) : QIcon();
}

}  // namespace chaoreo
