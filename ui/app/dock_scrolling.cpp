#include "ui/app/dock_scrolling.h"

#include <QAbstractScrollArea>
#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>
#include <algorithm>

namespace chaoreo {

void letDocksScroll(QMainWindow* window, const std::vector<QDockWidget*>& strips) {
  for (QDockWidget* dock : window->findChildren<QDockWidget*>()) {
    if (std::find(strips.begin(), strips.end(), dock) != strips.end()) continue;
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
