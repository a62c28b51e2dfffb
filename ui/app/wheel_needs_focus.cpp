#include "ui/app/wheel_needs_focus.h"

#include <QAbstractSpinBox>
#include <QComboBox>
#include <QEvent>
#include <QWidget>

namespace chaoreo {
namespace {

class WheelNeedsFocusFilter : public QObject {
 public:
  using QObject::QObject;

  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() != QEvent::Wheel) return false;
    auto* widget = qobject_cast<QWidget*>(watched);
    if (!widget || widget->hasFocus()) return false;
    // Not delivered to the box, and ignored: Qt passes an ignored wheel event to the parent.
    event->ignore();
    return true;
  }
};

}  // namespace

void takeWheelOnlyWhenFocused(QWidget* root) {
  auto* filter = new WheelNeedsFocusFilter(root);
  const auto guard = [filter](QWidget* box) {
    box->setFocusPolicy(Qt::StrongFocus);
    box->installEventFilter(filter);
  };
  for (QAbstractSpinBox* box : root->findChildren<QAbstractSpinBox*>()) guard(box);
  for (QComboBox* box : root->findChildren<QComboBox*>()) guard(box);
}

}  // namespace chaoreo
