#include "ui/app/make_action.h"

#include "ui/app/app_icon.h"

namespace chaoreo {

QAction* makeAction(QObject* parent, const QString& text, const QString& icon,
                    const QKeySequence& shortcut, const QString& tip) {
  auto* action = new QAction(icon.isEmpty() ? QIcon() : editorIcon(icon), text, parent);
  if (!shortcut.isEmpty()) action->setShortcut(shortcut);
  const QString described = tip.isEmpty() ? text : tip;
  const QString shortcutText = shortcut.toString(QKeySequence::NativeText);
  action->setToolTip(shortcutText.isEmpty() ? described
                                            : QString("%1 (%2)").arg(described, shortcutText));
  if (!tip.isEmpty()) action->setStatusTip(tip);
  return action;
}

}  // namespace chaoreo
