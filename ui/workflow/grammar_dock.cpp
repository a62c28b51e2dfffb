#include "ui/workflow/grammar_dock.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QFontMetrics>
#include <QLabel>
#include <QStyle>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "ui/document/document.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {
namespace {

QTableWidgetItem* number(double value, int decimals) {
  auto* item = new QTableWidgetItem;
  item->setData(Qt::DisplayRole, decimals == 0
                                     ? QVariant(static_cast<qlonglong>(std::llround(value)))
                                     : QVariant(std::round(value * 100) / 100));
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

GrammarDock::GrammarDock(Document* document, WorkflowController* controller, QWidget* parent)
    : QDockWidget(tr("Grammar"), parent), document_(document) {
  setObjectName("GrammarDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  auto* buttons = new QHBoxLayout;
  for (QAction* action : {controller->actions().trainGrammar, controller->actions().loadModel,
                          controller->actions().saveModel}) {
    auto* button = new QToolButton(body);
    button->setDefaultAction(action);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    buttons->addWidget(button);
  }
  buttons->addStretch();
  layout->addLayout(buttons);
  summary_ = new QLabel(body);
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  table_ = new QTableWidget(0, 5, body);
  table_->setObjectName("GrammarStats");
  // Words a dancer reads at a glance; the statistician's terms stay in the tooltips. Headers
  // take two lines and the frame count (the same for every joint) is in the summary, so the
  // table fits the dock of a 1366 px wide window.
  const std::array<std::pair<QString, QString>, 5> columns{{
      {tr("Joint"), tr("The joint of the skeleton")},
      {tr("Postures"), tr("How many orientations of this joint the grammar learned (its states)")},
      {tr("Typical\nerror °"),
       tr("95% of the corpus frames are within this angle of a learned posture (p95)")},
      {tr("Worst\nerror °"), tr("The largest angle between a corpus frame and its posture")},
      {tr("Moves"), tr("How many moves between postures the grammar allows (graph edges)")},
  }};
  for (int column = 0; column < static_cast<int>(columns.size()); ++column) {
    auto* header = new QTableWidgetItem(columns[static_cast<std::size_t>(column)].first);
    header->setToolTip(columns[static_cast<std::size_t>(column)].second);
    table_->setHorizontalHeaderItem(column, header);
  }
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  // The numbers take what their header and values need; the joint name takes the rest, so no
  // column is cut off in a narrow dock (issue 18: the last one was, at 1366 px). Measured here
  // rather than by ResizeToContents, which gave each number column ~105 px (room for a sort
  // arrow in every header) and so scrolled the table sideways at 1366 px.
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  fitNumberColumns();
  table_->setSortingEnabled(true);
  layout->addWidget(table_);
  setWidget(body);
  connect(document_, &Document::modelChanged, this, &GrammarDock::showModel);
  showModel();
}

void GrammarDock::showModel() {
  table_->setSortingEnabled(false);
  table_->setRowCount(0);
  const GrammarModel* model = document_->model();
  if (!model) {
    summary_->setText(
        tr("No grammar yet. Mark the clips of one genre as training corpus in the "
           "corpus browser, then Train Grammar."));
    return;
  }
  int moving = 0;
  long long states = 0;
  double worst = 0;
  std::string worstJoint;
  long long frames = 0;  // every joint learns from every corpus frame
  for (int joint : model->modelledJoints()) {
    const JointTrainingStats& stats = model->stats(joint);
    const std::string& name = model->skeleton().joints[static_cast<std::size_t>(joint)].name;
    states += model->stateCount(joint);
    if (!stats.isStatic) {
      ++moving;
      if (stats.error.p95Deg >= worst) {
        worst = stats.error.p95Deg;
        worstJoint = name;
      }
    }
    const int row = table_->rowCount();
    table_->insertRow(row);
    auto* nameItem = new QTableWidgetItem(QString::fromStdString(name) +
                                          (stats.isStatic ? tr(" (static)") : QString()));
    table_->setItem(row, 0, nameItem);
    table_->setItem(row, 1, number(model->stateCount(joint), 0));
    table_->setItem(row, 2, number(stats.error.p95Deg, 2));
    table_->setItem(row, 3, number(stats.error.maxDeg, 2));
    table_->setItem(row, 4, number(model->graph(joint).edgeCount(), 0));
    frames = std::max(frames, stats.samples);
  }
  table_->setSortingEnabled(true);
  // The richest vocabularies first; the one-state static joints sink to the end.
  table_->sortByColumn(1, Qt::DescendingOrder);
  fitNumberColumns();
  const auto clips = static_cast<int>(model->settings().sourceFiles.size());
  summary_->setText(tr("%1, %8 frames · %2 modelled joints (%3 moving) · %4 postures · %5 moves · "
                       "the least exact joint is within %6° on 95% of frames (%7)")
                        .arg(clips == 1 ? tr("1 clip") : tr("%1 clips").arg(clips))
                        .arg(model->modelledJoints().size())
                        .arg(moving)
                        .arg(states)
                        .arg(model->edgeCount())
                        .arg(worst, 0, 'f', 2)
                        .arg(QString::fromStdString(worstJoint))
                        .arg(frames));
}

void GrammarDock::fitNumberColumns() {
  const QFontMetrics values(table_->font());
  const QFontMetrics headers(table_->horizontalHeader()->font());
  // Cell margins on both sides and one sort arrow (only the sorted column shows it).
  const int room = 2 * table_->style()->pixelMetric(QStyle::PM_HeaderMargin, nullptr, table_) +
                   table_->style()->pixelMetric(QStyle::PM_HeaderMarkSize, nullptr, table_) + 8;
  for (int column = 1; column < table_->columnCount(); ++column) {
    int width = 0;
    if (const QTableWidgetItem* header = table_->horizontalHeaderItem(column)) {
      for (const QString& line : header->text().split('\n'))
        width = std::max(width, headers.horizontalAdvance(line));
    }
    for (int row = 0; row < table_->rowCount(); ++row) {
      if (const QTableWidgetItem* item = table_->item(row, column))
        width = std::max(width, values.horizontalAdvance(item->text()));
    }
    table_->setColumnWidth(column, width + room);
  }
}

}  // namespace chaoreo
