#include "ui/workflow/variation_inspector_dock.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include "core/chaos/chaotic_system.h"
#include "ui/commands/edit_variation_parameters_command.h"
#include "ui/document/document.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {
namespace {

QDoubleSpinBox* spin(QWidget* parent, double low, double high, int decimals, double step) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(low, high);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  // The value is taken when the user presses Enter or leaves the box, not at every keystroke:
  // a half-typed "0." would otherwise become an edit whose echo rewrites the text under the
  // cursor (typing 0.2 showed 0.000).
  box->setKeyboardTracking(false);
  return box;
}

QWidget* row(QWidget* parent, const std::array<QDoubleSpinBox*, 3>& boxes) {
  auto* w = new QWidget(parent);
  auto* layout = new QHBoxLayout(w);
  layout->setContentsMargins(0, 0, 0, 0);
  for (QDoubleSpinBox* box : boxes) layout->addWidget(box);
  return w;
}

}  // namespace

VariationInspectorDock::VariationInspectorDock(Document* document, WorkflowController* controller,
                                               QWidget* parent)
    : QDockWidget(tr("Variation"), parent), document_(document), controller_(controller) {
  setObjectName("VariationInspectorDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  auto* form = new QFormLayout;
  system_ = new QComboBox(body);
  system_->addItem(tr("Rössler"), "rossler");
  system_->addItem(tr("Lorenz"), "lorenz");
  form->addRow(tr("System"), system_);
  for (auto& box : abc_) box = spin(body, -100, 100, 3, 0.1);
  form->addRow(tr("a, b, c"), row(body, abc_));
  for (auto& box : initial_) box = spin(body, -100, 100, 3, 0.1);
  form->addRow(tr("Initial condition"), row(body, initial_));
  for (auto& box : perturbation_) box = spin(body, -10, 10, 3, 0.01);
  form->addRow(tr("Perturbation"), row(body, perturbation_));
  mapping_ = new QComboBox(body);
  mapping_->addItem(tr("Nearest in 3D"), "nearest3d");
  mapping_->addItem(tr("Nearest in the plane"), "nearest2d");
  mapping_->addItem(tr("Dabby (next x)"), "dabby");
  form->addRow(tr("Mapping"), mapping_);
  length_ = new QSpinBox(body);
  length_->setRange(0, 1000000);
  length_->setSpecialValueText(tr("as the source"));
  length_->setSuffix(tr(" frames"));
  length_->setKeyboardTracking(false);
  form->addRow(tr("Length"), length_);
  threshold_ = spin(body, 0.0, 10.0, 3, 0.01);
  threshold_->setToolTip(tr("Transitions scoring above this are jarring (red on the track)"));
  form->addRow(tr("Jarring above"), threshold_);
  // Which variation is shown: generating again can keep the one before, and its fills, here.
  shown_ = new QComboBox(body);
  shown_->setToolTip(tr("The variation shown, smoothed and exported"));
  form->insertRow(0, tr("Variation"), shown_);
  connect(shown_, &QComboBox::activated, document_,
          [this](int index) { document_->setActiveVariation(index); });
  layout->addLayout(form);
  auto* generate = new QToolButton(body);
  generate->setDefaultAction(controller_->actions().generateVariation);
  generate->setToolButtonStyle(Qt::ToolButtonTextOnly);
  generate->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  layout->addWidget(generate);
  facts_ = new QLabel(body);
  facts_->setWordWrap(true);
  layout->addWidget(facts_);
  layout->addStretch();
  setWidget(body);

  showParameters(document_->variationParameters());
  // Each user edit is one undo step that changes only its own field (the others keep their
  // exact values, not the boxes' rounded ones).
  auto edit = [this](const QString& field, auto change) {
    return [this, field, change] {
      if (showing_) return;
      const VariationParameters before = document_->variationParameters();
      VariationParameters after = before;
      change(after);
      if (after == before) return;
      document_->undoStack()->push(
          new EditVariationParametersCommand(document_, before, after, field, gesture_));
    };
  };
  // Picking a system also picks its classic a, b, c, so the flow is chaotic: one step.
  connect(system_, &QComboBox::activated, this, edit(tr("system"), [this](VariationParameters& p) {
            p.system = system_->currentData().toString().toStdString();
            p.systemParameters =
                (p.system == "lorenz" ? lorenzClassic() : rosslerBradleyStuart()).parameters;
          }));
  connect(mapping_, &QComboBox::activated, this,
          edit(tr("mapping"), [this](VariationParameters& p) {
            p.mapping = mapping_->currentData().toString().toStdString();
          }));
  connect(length_, &QSpinBox::valueChanged, this,
          edit(tr("length"), [this](VariationParameters& p) {
            p.length = length_->value() > 0 ? std::optional<int>(length_->value()) : std::nullopt;
          }));
  connect(threshold_, &QDoubleSpinBox::valueChanged, this,
          edit(tr("jarring threshold"),
               [this](VariationParameters& p) { p.jarringThreshold = threshold_->value(); }));
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const QString axis = QString(QChar("xyz"[i]));
    connect(abc_[k], &QDoubleSpinBox::valueChanged, this,
            edit(QString(QChar("abc"[i])),
                 [this, k](VariationParameters& p) { p.systemParameters[k] = abc_[k]->value(); }));
    connect(initial_[k], &QDoubleSpinBox::valueChanged, this,
            edit(tr("initial %1").arg(axis), [this, i, k](VariationParameters& p) {
              p.initialCondition[i] = initial_[k]->value();
            }));
    connect(perturbation_[k], &QDoubleSpinBox::valueChanged, this,
            edit(tr("perturbation %1").arg(axis), [this, i, k](VariationParameters& p) {
              p.perturbation[i] = perturbation_[k]->value();
            }));
  }
  // A value typed and committed (Enter, or leaving the box) ends the gesture: the arrows'
  // steps before it merge into one undo step, the next value typed is a step of its own.
  for (QAbstractSpinBox* box : body->findChildren<QAbstractSpinBox*>()) {
    connect(box, &QAbstractSpinBox::editingFinished, this, [this] { ++gesture_; });
  }
  // Undo, redo and a shown variation change the parameters: the boxes follow.
  connect(document_, &Document::variationParametersChanged, this,
          [this] { showParameters(document_->variationParameters()); });
  connect(document_, &Document::activeVariationChanged, this,
          &VariationInspectorDock::showActiveVariation);
  connect(document_, &Document::variationsChanged, this,
          &VariationInspectorDock::showActiveVariation);
  connect(document_, &Document::variationChanged, this,
          &VariationInspectorDock::showActiveVariation);
  showActiveVariation();
}

void VariationInspectorDock::showParameters(const VariationParameters& p) {
  showing_ = true;
  system_->setCurrentIndex(std::max(0, system_->findData(QString::fromStdString(p.system))));
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    abc_[k]->setValue(p.systemParameters[k]);
    initial_[k]->setValue(p.initialCondition[i]);
    perturbation_[k]->setValue(p.perturbation[i]);
  }
  mapping_->setCurrentIndex(std::max(0, mapping_->findData(QString::fromStdString(p.mapping))));
  length_->setValue(p.length.value_or(0));
  threshold_->setValue(p.jarringThreshold);
  showing_ = false;
}

void VariationInspectorDock::showActiveVariation() {
  const int active = document_->activeVariation();
  shown_->clear();
  for (int i = 0; i < document_->variationCount(); ++i) {
    shown_->addItem(QString::fromStdString(document_->variation(i).variation.name));
  }
  shown_->setCurrentIndex(active);
  shown_->setEnabled(document_->variationCount() > 1);
  if (active < 0) {
    facts_->setText(tr("Generate makes a variation of the clip shown in the viewer."));
    return;
  }
  const ProjectVariation& v = document_->variation(active).variation;
  // Showing a variation makes its parameters the next Generate's: not an edit, no undo step.
  document_->setVariationParameters(v.parameters);
  int jarring = 0;
  for (const ProjectTransition& t : v.transitions) jarring += t.jarring ? 1 : 0;
  facts_->setText(tr("<b>%1</b><br>%2 frames, %3 abrupt transitions, %4 jarring, %5 smoothed.")
                      .arg(QString::fromStdString(v.name).toHtmlEscaped())
                      .arg(v.order.size())
                      .arg(v.transitions.size())
                      .arg(jarring)
                      .arg(v.fills.size()));
}

}  // namespace chaoreo
