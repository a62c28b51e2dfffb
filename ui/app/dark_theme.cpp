#include "ui/app/dark_theme.h"

#include <QApplication>
#include <QFont>
#include <QPalette>
#include <QStyleFactory>

namespace chaoreo {

void applyDarkTheme(QApplication& application) {
  application.setStyle(QStyleFactory::create("Fusion"));
  QPalette palette;
  const QColor window(45, 47, 51);
  const QColor base(33, 35, 38);
  const QColor text(214, 217, 222);
  const QColor accent(78, 140, 214);
  palette.setColor(QPalette::Window, window);
  palette.setColor(QPalette::WindowText, text);
  palette.setColor(QPalette::Base, base);
  palette.setColor(QPalette::AlternateBase, QColor(39, 41, 45));
  palette.setColor(QPalette::ToolTipBase, QColor(25, 27, 30));
  palette.setColor(QPalette::ToolTipText, text);
  palette.setColor(QPalette::PlaceholderText, QColor(120, 124, 130));
  palette.setColor(QPalette::Text, text);
  palette.setColor(QPalette::Button, QColor(54, 57, 62));
  palette.setColor(QPalette::ButtonText, text);
  palette.setColor(QPalette::BrightText, Qt::white);
  palette.setColor(QPalette::Highlight, accent);
  palette.setColor(QPalette::HighlightedText, Qt::white);
  palette.setColor(QPalette::Link, accent.lighter(130));
  palette.setColor(QPalette::Light, QColor(70, 73, 78));
  palette.setColor(QPalette::Midlight, QColor(60, 63, 68));
  palette.setColor(QPalette::Mid, QColor(40, 42, 46));
  palette.setColor(QPalette::Dark, QColor(28, 29, 32));
  palette.setColor(QPalette::Shadow, QColor(15, 15, 17));
  for (auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText}) {
    palette.setColor(QPalette::Disabled, role, QColor(110, 113, 118));
  }
  application.setPalette(palette);

  QFont font = application.font();
  if (font.pointSizeF() < 9.5) font.setPointSizeF(9.5);
  application.setFont(font);

  application.setStyleSheet(R"(
    QMainWindow::separator { background: #232528; width: 3px; height: 3px; }
    QDockWidget { titlebar-close-icon: none; }
    QDockWidget::title { background: #36393e; padding: 5px 8px; text-align: left; }
    QToolBar { background: #34373c; border: none; border-bottom: 1px solid #232528; spacing: 2px; padding: 2px 6px; }
    QToolButton { border-radius: 3px; padding: 3px; }
    QToolButton:hover { background: #454950; }
    QToolButton:checked { background: #3d5f8a; }
    QToolButton#qt_toolbar_ext_button { background: #5a5f68; min-width: 14px; }
    QStatusBar { background: #2a2c30; color: #a9adb4; }
    QStatusBar QLabel { padding: 0 8px; }
    QHeaderView::section { background: #383b40; color: #c4c7cc; border: none;
                           border-right: 1px solid #2a2c30; padding: 4px 6px; }
    QTableView { border: 1px solid #26282b; selection-background-color: #3d5f8a; }
    QGroupBox { border: 1px solid #3c3f44; border-radius: 4px; margin-top: 10px; padding-top: 6px; }
    QGroupBox::title { subcontrol-origin: margin; left: 8px; padding: 0 4px; color: #9fb8d8; }
    QLabel#HintLabel { color: #80858c; }
    QLabel#TimeReadout { color: #c9ccd2; font-family: monospace; padding-left: 6px; }
  )");
}

}  // namespace chaoreo
