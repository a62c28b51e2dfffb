#pragma once
// The smoothing controls beside the track's Smooth button: how long a fill is (the search's
// natural length, or frames, seconds or counts of the music) and whether it keeps the dance's
// length or is inserted. They show and edit the document's SmoothingChoice, one
// SetSmoothingChoiceCommand per edit; the next Smooth fills with it.

#include <QWidget>

#include "core/variation/smoothing_choice.h"

class QComboBox;
class QDoubleSpinBox;

namespace chaoreo {

class Document;

class SmoothingControls : public QWidget {
  Q_OBJECT

 public:
  explicit SmoothingControls(Document* document, QWidget* parent = nullptr);

 private:
  void show(const SmoothingChoice& choice);  // the document's choice into the widgets
  void edit(const SmoothingChoice& choice);  // a user's change, as an undo step

  Document* document_;
  QDoubleSpinBox* length_ = nullptr;
  QComboBox* unit_ = nullptr;
  QComboBox* mode_ = nullptr;
};

}  // namespace chaoreo
