#include "ui/workflow/smoothing_controls.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>

#include "ui/commands/set_smoothing_choice_command.h"
#include "ui/document/document.h"

namespace chaoreo {
namespace {

using Unit = SmoothingChoice::Unit;

struct UnitRange {
  double low, high, step, start;  // start: the value a switch to this unit begins with
  int decimals;
};

// Frames up to the fill limit; seconds and counts as a dancer counts a transition.
UnitRange rangeOf(Unit unit) {
  switch (unit) {
    case Unit::Frames:
      return {1, kMaxFillFrames, 1, 15, 0};
    case Unit::Seconds:
      return {0.05, 60, 0.1, 0.5, 2};
    case Unit::Counts:
      return {0.25, 64, 0.5, 2, 2};
    case Unit::Natural:
      break;
  }
  return {0, 0, 1, 0, 0};
}

}  // namespace

SmoothingControls::SmoothingControls(Document* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  row->setSpacing(2);
  auto* label = new QLabel(tr("Fill"), this);
  row->addWidget(label);
  length_ = new QDoubleSpinBox(this);
  length_->setObjectName("SmoothingLength");
  // Taken on Enter or leaving the box, not per keystroke (a half-typed "0." is no edit).
  length_->setKeyboardTracking(false);
  length_->setToolTip(tr("How long each fill of the next Smooth is"));
  label->setBuddy(length_);
  row->addWidget(length_);
  unit_ = new QComboBox(this);
  unit_->setObjectName("SmoothingUnit");
  unit_->addItem(tr("natural length"), static_cast<int>(Unit::Natural));
  unit_->addItem(tr("frames"), static_cast<int>(Unit::Frames));
  unit_->addItem(tr("seconds"), static_cast<int>(Unit::Seconds));
  unit_->addItem(tr("counts"), static_cast<int>(Unit::Counts));
  unit_->setToolTip(
      tr("Natural: as long as the grammar's path between the two postures (at least 1/3 s). "
         "Counts are beats of the project's music, at its tempo."));
  row->addWidget(unit_);
  mode_ = new QComboBox(this);
  mode_->setObjectName("SmoothingMode");
  mode_->addItem(tr("keep length"), static_cast<int>(SmoothingMode::KeepLength));
  mode_->addItem(tr("insert"), static_cast<int>(SmoothingMode::Insert));
  mode_->setToolTip(
      tr("Keep length: the fill replaces frames around the cut, so the dance stays on its "
         "music. Insert: the fill goes between the two frames and the dance gets longer."));
  row->addWidget(mode_);

  connect(length_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
    SmoothingChoice choice = document_->smoothingChoice();
    choice.value = value;
    edit(choice);
  });
  connect(unit_, &QComboBox::activated, this, [this](int index) {
    SmoothingChoice choice = document_->smoothingChoice();
    const auto unit = static_cast<Unit>(unit_->itemData(index).toInt());
    if (unit == choice.unit) return;
    choice.unit = unit;
    choice.value = rangeOf(unit).start;
    edit(choice);
  });
  connect(mode_, &QComboBox::activated, this, [this](int index) {
    SmoothingChoice choice = document_->smoothingChoice();
    choice.mode = static_cast<SmoothingMode>(mode_->itemData(index).toInt());
    edit(choice);
  });
  connect(document_, &Document::smoothingChoiceChanged, this,
          [this] { show(document_->smoothingChoice()); });
  show(document_->smoothingChoice());
}

void SmoothingControls::show(const SmoothingChoice& choice) {
  const QSignalBlocker blockLength(length_);
  const QSignalBlocker blockUnit(unit_);
  const QSignalBlocker blockMode(mode_);
  const UnitRange r = rangeOf(choice.unit);
  length_->setDecimals(r.decimals);
  length_->setRange(r.low, r.high);
  length_->setSingleStep(r.step);
  length_->setValue(choice.value);
  const bool natural = choice.unit == Unit::Natural;
  length_->setEnabled(!natural);
  // A natural fill has no number of its own: the box shows a dash rather than a stale value.
  length_->setSpecialValueText(natural ? tr("–") : QString());
  unit_->setCurrentIndex(unit_->findData(static_cast<int>(choice.unit)));
  mode_->setCurrentIndex(mode_->findData(static_cast<int>(choice.mode)));
}

void SmoothingControls::edit(const SmoothingChoice& choice) {
  if (choice == document_->smoothingChoice() || choice.validate()) {
    show(document_->smoothingChoice());
    return;
  }
  document_->undoStack()->push(new SetSmoothingChoiceCommand(document_, choice));
}

}  // namespace chaoreo
