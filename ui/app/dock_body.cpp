#include "ui/app/dock_body.h"

#include <QDockWidget>
#include <QVBoxLayout>
#include <QWidget>

namespace chaoreo {

QVBoxLayout* makeDockBody(QDockWidget* dock, const char* objectName, const QMargins& margins) {
  dock->setObjectName(objectName);
  auto* body = new QWidget(dock);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(margins);
  dock->setWidget(body);
  return layout;
}

}  // namespace chaoreo
