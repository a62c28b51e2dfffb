#include "ui/vocabulary/vocabulary_dock.h"

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "core/grammar/grammar_model.h"
#include "ui/app/dock_body.h"
#include "ui/document/document.h"
#include "ui/vocabulary/posture_thumbnail.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {
namespace {
enum Column { Preview, State, Label, Visits, ColumnCount };
}  // namespace

VocabularyDock::VocabularyDock(Document* document, WorkflowController* controller, QWidget* parent)
    : QDockWidget(tr("Vocabulary"), parent), document_(document), controller_(controller) {
  QVBoxLayout* layout = makeDockBody(this, "VocabularyDock");
  QWidget* body = layout->parentWidget();
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Joint"), body));
  joint_ = new QComboBox(body);
  bar->addWidget(joint_, 1);
  bar->addWidget(new QLabel(tr("Pictures"), body));
  pictureSize_ = new QComboBox(body);
  pictureSize_->setObjectName("VocabularyPictureSize");
  pictureSize_->addItem(tr("Small"), 56);
  pictureSize_->addItem(tr("Medium"), 96);
  pictureSize_->addItem(tr("Large"), 160);
  pictureSize_->setCurrentIndex(1);
  pictureSize_->setToolTip(tr("How big each state's front and side pictures are"));
  bar->addWidget(pictureSize_);
  layout->addLayout(bar);
  table_ = new QTableWidget(0, ColumnCount, body);
  table_->setObjectName("VocabularyStates");
  table_->setHorizontalHeaderLabels({tr("Posture"), tr("State"), tr("Label"), tr("Visits")});
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setSectionResizeMode(Label, QHeaderView::Stretch);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  layout->addWidget(table_, 1);
  auto* buttons = new QHBoxLayout;
  auto* remove = new QPushButton(tr("Delete"), body);
  auto* merge = new QPushButton(tr("Merge"), body);
  auto* import = new QPushButton(tr("Import…"), body);
  auto* exportButton = new QPushButton(tr("Export…"), body);
  remove->setToolTip(tr("Delete the selected states; their frames snap to the nearest state left"));
  merge->setToolTip(tr("Merge the selected states into the first of them"));
  for (QPushButton* b : {remove, merge, import, exportButton}) buttons->addWidget(b);
  layout->addLayout(buttons);

  connect(document_, &Document::modelChanged, this, &VocabularyDock::fillJoints);
  connect(joint_, &QComboBox::currentIndexChanged, this, &VocabularyDock::showJoint);
  connect(pictureSize_, &QComboBox::currentIndexChanged, this, &VocabularyDock::showJoint);
  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (filling_ || item->column() != Label) return;
    renameState(table_->item(item->row(), State)->data(Qt::DisplayRole).toInt(), item->text());
  });
  connect(remove, &QPushButton::clicked, this, [this] { deleteStates(selectedStates()); });
  connect(merge, &QPushButton::clicked, this, [this] { mergeStates(selectedStates()); });
  connect(import, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Import Vocabulary"), {},
                                                      tr("Vocabulary JSON (*.json)"));
    if (!path.isEmpty()) importVocabularies(path);
  });
  connect(exportButton, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export Vocabulary"), "vocabulary.json", tr("Vocabulary JSON (*.json)"));
    if (path.isEmpty()) return;
    try {
      exportVocabularies(path);
    } catch (const std::exception& e) {
      QMessageBox::warning(this, tr("Could Not Export"), QString::fromStdString(e.what()));
    }
  });
  fillJoints();
}

QString VocabularyDock::jointName() const {
  return joint_->currentText();
}

void VocabularyDock::fillJoints() {
  const QString previous = joint_->currentText();
  {
    QSignalBlocker block(joint_);
    joint_->clear();
    if (const GrammarModel* model = document_->model()) {
      for (int joint : model->modelledJoints()) {
        if (model->stats(joint).isStatic) continue;
        joint_->addItem(
            QString::fromStdString(model->skeleton().joints[static_cast<std::size_t>(joint)].name),
            joint);
      }
      joint_->setCurrentIndex(std::max(0, joint_->findText(previous)));
    }
  }
  showJoint();
}

void VocabularyDock::showJoint() {
  filling_ = true;
  table_->setRowCount(0);
  const GrammarModel* model = document_->model();
  if (model && joint_->currentIndex() >= 0) {
    const int joint = joint_->currentData().toInt();
    const Vocabulary& vocabulary = model->vocabulary(joint);
    const TransitionGraph& graph = model->graph(joint);
    const int height = pictureHeight();
    table_->setIconSize(QSize(2 * height, height));
    table_->verticalHeader()->setDefaultSectionSize(height + 6);
    table_->setRowCount(vocabulary.size());
    for (int s = 0; s < vocabulary.size(); ++s) {
      auto* preview = new QTableWidgetItem;
      preview->setIcon(
          QIcon(postureThumbnail(model->skeleton(), joint, vocabulary.state(s), height)));
      preview->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
      auto* state = new QTableWidgetItem;
      state->setData(Qt::DisplayRole, s);
      state->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
      auto* label = new QTableWidgetItem(QString::fromStdString(vocabulary.label(s)));
      auto* visits = new QTableWidgetItem;
      visits->setData(Qt::DisplayRole, static_cast<qlonglong>(graph.outCount(s)));
      visits->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
      table_->setItem(s, Preview, preview);
      table_->setItem(s, State, state);
      table_->setItem(s, Label, label);
      table_->setItem(s, Visits, visits);
    }
  }
  table_->resizeColumnToContents(Preview);
  filling_ = false;
}

int VocabularyDock::pictureHeight() const {
  return pictureSize_->currentData().toInt();
}

std::vector<int> VocabularyDock::selectedStates() const {
  std::vector<int> states;
  for (const QModelIndex& index : table_->selectionModel()->selectedRows(State)) {
    states.push_back(index.data().toInt());
  }
  return states;
}

bool VocabularyDock::renameState(int state, const QString& label) {
  const GrammarModel* model = document_->model();
  if (!model) return false;
  VocabularySet set = vocabulariesOf(*model);
  Vocabulary& v = set.at(jointName().toStdString());
  if (state < 0 || state >= v.size()) return false;
  v.setLabel(state, label.toStdString());
  return controller_->startRetraining(std::move(set),
                                      tr("Rename %1 state %2").arg(jointName()).arg(state));
}

bool VocabularyDock::deleteStates(std::vector<int> states) {
  const GrammarModel* model = document_->model();
  if (!model || states.empty()) return false;
  VocabularySet set = vocabulariesOf(*model);
  Vocabulary& v = set.at(jointName().toStdString());
  std::sort(states.begin(), states.end());
  states.erase(std::unique(states.begin(), states.end()), states.end());
  if (static_cast<int>(states.size()) >= v.size()) return false;  // a joint keeps one state
  for (auto it = states.rbegin(); it != states.rend(); ++it) v.removeState(*it);
  return controller_->startRetraining(
      std::move(set),
      tr("Delete %n state(s) of %1", nullptr, static_cast<int>(states.size())).arg(jointName()));
}

bool VocabularyDock::mergeStates(std::vector<int> states) {
  const GrammarModel* model = document_->model();
  if (!model || states.size() < 2) return false;
  VocabularySet set = vocabulariesOf(*model);
  Vocabulary& v = set.at(jointName().toStdString());
  const int keep = states.front();
  std::vector<int> gone(states.begin() + 1, states.end());
  std::sort(gone.begin(), gone.end());
  gone.erase(std::unique(gone.begin(), gone.end()), gone.end());
  gone.erase(std::remove(gone.begin(), gone.end(), keep), gone.end());
  // The merged state sits at the visit-weighted mean of the states it absorbs (quaternions
  // flipped into one hemisphere first, then normalised: fine for nearby orientations).
  const TransitionGraph& graph = model->graph(joint_->currentData().toInt());
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  const Eigen::Quaterniond reference = v.state(keep);
  std::vector<int> all = gone;
  all.push_back(keep);
  for (int s : all) {
    Eigen::Quaterniond q = v.state(s);
    if (q.dot(reference) < 0) q.coeffs() = -q.coeffs();
    sum += q.coeffs() * static_cast<double>(std::max<std::int64_t>(1, graph.outCount(s)));
  }
  v.setState(keep, Eigen::Quaterniond(sum.normalized()));
  for (auto it = gone.rbegin(); it != gone.rend(); ++it) v.removeState(*it);
  return controller_->startRetraining(
      std::move(set),
      tr("Merge %n state(s) of %1", nullptr, static_cast<int>(all.size())).arg(jointName()));
}

bool VocabularyDock::importVocabularies(const QString& path) {
  try {
    VocabularySet imported = loadVocabularies(path.toStdString());
    VocabularySet set;
    if (const GrammarModel* model = document_->model()) set = vocabulariesOf(*model);
    for (auto& [joint, vocabulary] : imported) set[joint] = std::move(vocabulary);
    return controller_->startRetraining(std::move(set), tr("Import vocabulary"));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Could Not Import"), QString::fromStdString(e.what()));
    return false;
  }
}

void VocabularyDock::exportVocabularies(const QString& path) const {
  const GrammarModel* model = document_->model();
  if (!model) throw std::invalid_argument("there is no grammar to export");
  saveVocabularies(path.toStdString(), vocabulariesOf(*model));
}

}  // namespace chaoreo
