#pragma once
// The corpus browser dock: every open clip with its length, rate and skeleton, a filter,
// training marks. Double-click shows a clip; the context menu puts one beside the shown clip.

#include <QDockWidget>

#include "ui/document/document.h"

class QLineEdit;
class QSortFilterProxyModel;
class QTableView;

namespace chaoreo {

class ClipTableModel;

class CorpusBrowserDock : public QDockWidget {
  Q_OBJECT

 public:
  CorpusBrowserDock(Document* document, QAction* openAction, QWidget* parent = nullptr);

  QTableView* view() { return view_; }

 private:
  int clipAt(const QModelIndex& proxyIndex) const;
  void showContextMenu(const QPoint& position);

  Document* document_;
  ClipTableModel* model_;
  QSortFilterProxyModel* proxy_;
  QTableView* view_;
  QLineEdit* filter_;
};

}  // namespace chaoreo
