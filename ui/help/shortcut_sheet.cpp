#include "ui/help/shortcut_sheet.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QKeySequence>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace chaoreo {
namespace {

QString plainText(QString text) {
  // "&&" is a literal ampersand; a single "&" marks the mnemonic.
  text.replace("&&", "\x01").remove('&').replace("\x01", "&");
  return text.remove(QStringLiteral("…")).trimmed();
}

// A submenu's commands stay under their top menu, named with the submenu ("Camera › Front
// View"), so each menu is one group on the sheet.
void collect(const QMenu& menu, const QString& place, const QString& prefix,
             std::vector<ShortcutRow>& rows) {
  for (QAction* action : menu.actions()) {
    if (action->isSeparator()) continue;
    if (QMenu* sub = action->menu()) {
      collect(*sub, place, prefix + plainText(sub->title()) + QStringLiteral(" › "), rows);
      continue;
    }
    QStringList keys;
    for (const QKeySequence& key : action->shortcuts()) {
      if (!key.isEmpty()) keys << key.toString(QKeySequence::NativeText);
    }
    if (!keys.isEmpty()) {
      rows.push_back({place, prefix + plainText(action->text()), keys.join(", ")});
    }
  }
}

}  // namespace

std::vector<ShortcutRow> menuShortcuts(const QMenuBar& bar) {
  std::vector<ShortcutRow> rows;
  for (QAction* action : bar.actions()) {
    if (QMenu* menu = action->menu()) collect(*menu, plainText(menu->title()), {}, rows);
  }
  return rows;
}

std::vector<ShortcutRow> viewerGestures() {
  const QString view = QObject::tr("3D view");
  return {
      {view, QObject::tr("Turn the camera around the dancer"), QObject::tr("Left drag")},
      {view, QObject::tr("Slide the camera"), QObject::tr("Middle drag, Shift+Left drag")},
      {view, QObject::tr("Move the camera closer or away"), QObject::tr("Wheel, Right drag")},
      {view, QObject::tr("Select the joint under the mouse"), QObject::tr("Left click")},
      {view, QObject::tr("Turn the camera"), QObject::tr("Ctrl+Arrow keys")},
      {view, QObject::tr("Slide the camera"), QObject::tr("Ctrl+Shift+Arrow keys")},
      {view, QObject::tr("Closer / away"), QObject::tr("+, −")},
  };
}

ShortcutSheet::ShortcutSheet(const QMenuBar& bar, QWidget* parent) : QDialog(parent) {
  setObjectName("ShortcutSheet");
  setWindowTitle(tr("Keyboard Shortcuts"));
  auto* layout = new QVBoxLayout(this);
  filter_ = new QLineEdit(this);
  filter_->setPlaceholderText(tr("Find a command or a key"));
  filter_->setClearButtonEnabled(true);
  layout->addWidget(filter_);
  tree_ = new QTreeWidget(this);
  tree_->setColumnCount(2);
  tree_->setHeaderLabels({tr("Command"), tr("Keys")});
  tree_->setRootIsDecorated(false);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  std::vector<ShortcutRow> rows = menuShortcuts(bar);
  for (ShortcutRow& row : viewerGestures()) rows.push_back(std::move(row));
  QTreeWidgetItem* group = nullptr;
  for (const ShortcutRow& row : rows) {
    if (!group || group->text(0) != row.place) {
      group = new QTreeWidgetItem(tree_, {row.place});
      QFont bold = group->font(0);
      bold.setBold(true);
      group->setFont(0, bold);
      group->setFlags(Qt::ItemIsEnabled);
      group->setFirstColumnSpanned(true);
    }
    new QTreeWidgetItem(group, {row.command, row.keys});
  }
  tree_->setRootIsDecorated(false);
  tree_->expandAll();
  layout->addWidget(tree_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  connect(filter_, &QLineEdit::textChanged, this, &ShortcutSheet::applyFilter);
  resize(520, 640);
}

void ShortcutSheet::applyFilter(const QString& text) {
  for (int g = 0; g < tree_->topLevelItemCount(); ++g) {
    QTreeWidgetItem* group = tree_->topLevelItem(g);
    int shown = 0;
    for (int i = 0; i < group->childCount(); ++i) {
      QTreeWidgetItem* item = group->child(i);
      const bool match = text.isEmpty() || item->text(0).contains(text, Qt::CaseInsensitive) ||
                         item->text(1).contains(text, Qt::CaseInsensitive) ||
                         group->text(0).contains(text, Qt::CaseInsensitive);
      item->setHidden(!match);
      shown += match ? 1 : 0;
    }
    group->setHidden(shown == 0);
  }
}

}  // namespace chaoreo
