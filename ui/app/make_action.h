#pragma once
// The one way the editor makes a QAction: text, icon (":/icons/<name>.svg", none for ""),
// shortcut and a tip shown as tooltip (with the shortcut) and in the status bar.

#include <QAction>
#include <QKeySequence>
#include <QString>

namespace chaoreo {

QAction* makeAction(QObject* parent, const QString& text, const QString& icon,
                    const QKeySequence& shortcut = {}, const QString& tip = {});

}  // namespace chaoreo
