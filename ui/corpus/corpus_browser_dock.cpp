#include "ui/corpus/corpus_browser_dock.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

#include "ui/app/dock_body.h"
#include "ui/commands/change_training_set_command.h"
#include "ui/corpus/capture_rate_delegate.h"
#include "ui/corpus/clip_table_model.h"

namespace chaoreo {

CorpusBrowserDock::CorpusBrowserDock(Document* document, QAction* openAction, QWidget* parent)
    : QDockWidget(tr("Corpus"), parent), document_(document) {
  setMinimumWidth(300);
  QVBoxLayout* column = makeDockBody(this, "CorpusBrowserDock", QMargins(6, 4, 6, 6));
  QWidget* body = column->parentWidget();
  column->setSpacing(4);

  auto* row = new QHBoxLayout;
  filter_ = new QLineEdit(body);
  filter_->setPlaceholderText(tr("Filter clips"));
  filter_->setClearButtonEnabled(true);
  row->addWidget(filter_, 1);
  auto* add = new QToolButton(body);
  add->setDefaultAction(openAction);
  add->setAutoRaise(true);
  row->addWidget(add);
  column->addLayout(row);

  model_ = new ClipTableModel(document_, this);
  proxy_ = new QSortFilterProxyModel(this);
  proxy_->setSourceModel(model_);
  proxy_->setFilterKeyColumn(ClipTableModel::Name);
  proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
  view_ = new QTableView(body);
  view_->setModel(proxy_);
  view_->setSortingEnabled(true);
  view_->sortByColumn(-1, Qt::AscendingOrder);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setSelectionMode(QAbstractItemView::SingleSelection);
  // Double-click views a clip, so editing (the fps column) starts with a click on the selected
  // row or F2.
  view_->setEditTriggers(QAbstractItemView::SelectedClicked | QAbstractItemView::EditKeyPressed);
  view_->setItemDelegateForColumn(ClipTableModel::FrameRate, new CaptureRateDelegate(view_));
  view_->setAlternatingRowColors(true);
  view_->setShowGrid(false);
  view_->setWordWrap(false);
  view_->verticalHeader()->hide();
  view_->verticalHeader()->setDefaultSectionSize(24);
  // Fixed narrow number columns leave the clip name the room it needs.
  QHeaderView* header = view_->horizontalHeader();
  header->setSectionResizeMode(QHeaderView::Fixed);
  header->setSectionResizeMode(ClipTableModel::Name, QHeaderView::Stretch);
  const std::pair<int, int> widths[] = {{ClipTableModel::Training, 48},
                                        {ClipTableModel::Frames, 64},
                                        {ClipTableModel::Duration, 60},
                                        {ClipTableModel::FrameRate, 48},
                                        {ClipTableModel::Skeleton, 56}};
  for (const auto& [section, width] : widths) header->resizeSection(section, width);
  view_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  view_->setTextElideMode(Qt::ElideMiddle);
  view_->setContextMenuPolicy(Qt::CustomContextMenu);
  view_->setToolTip(tr("Double-click a clip to view it; right-click to show one beside it"));
  column->addWidget(view_, 1);

  auto* hint = new QLabel(tr("Double-click to view · right-click to compare"), body);
  hint->setObjectName("HintLabel");
  column->addWidget(hint);

  connect(filter_, &QLineEdit::textChanged, proxy_, &QSortFilterProxyModel::setFilterFixedString);
  connect(view_, &QTableView::doubleClicked, this,
          [this](const QModelIndex& index) { document_->setActiveClip(clipAt(index)); });
  connect(view_, &QTableView::customContextMenuRequested, this,
          &CorpusBrowserDock::showContextMenu);
}

int CorpusBrowserDock::clipAt(const QModelIndex& proxyIndex) const {
  return proxyIndex.isValid() ? proxy_->mapToSource(proxyIndex).row() : -1;
}

void CorpusBrowserDock::showContextMenu(const QPoint& position) {
  const int clip = clipAt(view_->indexAt(position));
  if (clip < 0) return;
  QMenu menu(this);
  menu.addAction(tr("View"), this, [this, clip] { document_->setActiveClip(clip); });
  if (clip != document_->activeClipIndex()) {
    QAction* beside = menu.addAction(tr("Show Beside Current Clip"), this, [this, clip] {
      document_->setCompareClip(document_->compareClipIndex() == clip ? -1 : clip);
    });
    beside->setCheckable(true);
    beside->setChecked(document_->compareClipIndex() == clip);
  }
  if (document_->compareClipIndex() >= 0) {
    menu.addAction(tr("Hide Compared Clip"), this, [this] { document_->setCompareClip(-1); });
  }
  menu.addSeparator();
  QAction* training = menu.addAction(tr("Use for Training"), this, [this, clip] {
    document_->undoStack()->push(
        new ChangeTrainingSetCommand(document_, clip, !document_->isTraining(clip)));
  });
  training->setCheckable(true);
  training->setChecked(document_->isTraining(clip));
  menu.exec(view_->viewport()->mapToGlobal(position));
}

}  // namespace chaoreo
