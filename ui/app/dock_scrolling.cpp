#include "ui/app/dock_scrolling.h"

#include <QAbstractScrollArea>
#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>

namespace chaoreo {

void letDocksScroll(QMainWindow* window) {
  for (QDockWidget* dock : window->findChildren<QDockWidget*>()) {
    QWidget* content = dock->widget();
    if (!content || qobject_cast<QAbstractScrollArea*>(content)) continue;
    auto* scroll = new QScrollArea(dock);
    scroll->setObjectName(dock->objectName() + "Scroll");
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    scroll->setWidget(content);  // takes it from the dock
    dock->setWidget(scroll);
  }
}

}  // namespace chaoreo
