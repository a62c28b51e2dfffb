#include "ui/graph/transition_graph_dock.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QVBoxLayout>

#include "core/grammar/grammar_model.h"
#include "ui/app/dock_body.h"
#include "ui/document/document.h"
#include "ui/graph/transition_graph_view.h"

namespace chaoreo {
namespace {
constexpr int kDefaultShownStates = 40;  // readable in a dock; the user can ask for more
constexpr int kMostShownStates = 300;    // the force layout is quadratic in the states
}  // namespace

TransitionGraphDock::TransitionGraphDock(Document* document, QWidget* parent)
    : QDockWidget(tr("Transition Graph"), parent), document_(document) {
  QVBoxLayout* layout = makeDockBody(this, "TransitionGraphDock");
  QWidget* body = layout->parentWidget();
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Joint"), body));
  joint_ = new QComboBox(body);
  joint_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  bar->addWidget(joint_);
  shownStates_ = new QSpinBox(body);
  shownStates_->setRange(5, kMostShownStates);
  shownStates_->setValue(kDefaultShownStates);
  shownStates_->setPrefix(tr("up to "));
  shownStates_->setSuffix(tr(" states"));
  shownStates_->setToolTip(tr("How many of the joint's most visited states to draw"));
  bar->addWidget(shownStates_);
  bar->addStretch();
  layout->addLayout(bar);
  view_ = new TransitionGraphView(body);
  view_->setObjectName("TransitionGraphView");
  layout->addWidget(view_, 1);
  connect(document_, &Document::modelChanged, this, &TransitionGraphDock::fillJoints);
  connect(joint_, &QComboBox::currentIndexChanged, this, &TransitionGraphDock::showGraph);
  connect(shownStates_, &QSpinBox::valueChanged, this, &TransitionGraphDock::showGraph);
  connect(document_, &Document::currentFrameChanged, this, &TransitionGraphDock::showCurrentState);
  connect(document_, &Document::activeClipChanged, this, &TransitionGraphDock::showCurrentState);
  fillJoints();
}

void TransitionGraphDock::fillJoints() {
  const QString previous = joint_->currentText();
  QSignalBlocker block(joint_);
  joint_->clear();
  const GrammarModel* model = document_->model();
  if (model) {
    // Moving joints only: a static joint's graph is one state with a self-loop. The first one
    // shown is the richest graph that is drawn whole (every state, so the lit one is always
    // there), else the richest.
    int busiest = -1;
    int busiestEdges = -1;
    int whole = -1;
    int wholeEdges = -1;
    for (int joint : model->modelledJoints()) {
      if (model->stats(joint).isStatic) continue;
      joint_->addItem(
          QString::fromStdString(model->skeleton().joints[static_cast<std::size_t>(joint)].name),
          joint);
      const int edges = model->graph(joint).edgeCount();
      if (edges > busiestEdges) {
        busiestEdges = edges;
        busiest = joint_->count() - 1;
      }
      if (model->stateCount(joint) <= shownStates_->value() && edges > wholeEdges) {
        wholeEdges = edges;
        whole = joint_->count() - 1;
      }
    }
    if (whole >= 0) busiest = whole;
    const int again = joint_->findText(previous);
    joint_->setCurrentIndex(again >= 0 ? again : std::max(busiest, 0));
  }
  showGraph();
}

void TransitionGraphDock::showJoint(const QString& name) {
  const int index = joint_->findText(name);
  if (index >= 0) joint_->setCurrentIndex(index);
}

void TransitionGraphDock::showGraph() {
  const int joint = joint_->currentIndex() >= 0 ? joint_->currentData().toInt() : -1;
  view_->setGraph(document_->sharedModel(), joint, shownStates_->value());
  showCurrentState();
}

void TransitionGraphDock::showCurrentState() {
  const GrammarModel* model = document_->model();
  const LoadedClip* clip = document_->activeClip();
  const int joint = view_->joint();
  if (!model || !clip || joint < 0 || clip->clip->skeleton.jointCount() != model->jointCount() ||
      document_->frameCount() == 0) {
    view_->setCurrentState(-1);
    return;
  }
  view_->setCurrentState(
      model->snap(joint, clip->clip->motion.rotation(joint, document_->currentFrame())));
}

}  // namespace chaoreo
