#include "ui/workflow/grammar_dock.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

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
  table_ = new QTableWidget(0, 6, body);
  table_->setObjectName("GrammarStats");
  table_->setHorizontalHeaderLabels({tr("Joint"), tr("States"), tr("p95 error °"),
                                     tr("Max error °"), tr("Samples"), tr("Edges")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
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
    table_->setItem(row, 4, number(static_cast<double>(stats.samples), 0));
    table_->setItem(row, 5, number(model->graph(joint).edgeCount(), 0));
  }
  table_->setSortingEnabled(true);
  // The richest vocabularies first; the one-state static joints sink to the end.
  table_->sortByColumn(1, Qt::DescendingOrder);
  summary_->setText(
      tr("%1 clips · %2 modelled joints (%3 moving) · %4 states · %5 transitions · worst moving "
         "p95 error %6° (%7)")
          .arg(model->settings().sourceFiles.size())
          .arg(model->modelledJoints().size())
          .arg(moving)
          .arg(states)
          .arg(model->edgeCount())
          .arg(worst, 0, 'f', 2)
          .arg(QString::fromStdString(worstJoint)));
}

}  // namespace chaoreo
