#pragma once
// The Inspector's Dancer row: who dances the shown take — a name field (the viewer's caption
// shows it) and a colour swatch (the body is drawn in it). A variation has no dancer of
// its own: the row is disabled while one is shown (it is drawn in the colour of its place).

#include <QColor>
#include <QWidget>

#include "ui/document/document.h"

class QLineEdit;
class QToolButton;

namespace chaoreo {

class DancerRow : public QWidget {
  Q_OBJECT

 public:
  DancerRow(Document* document, QWidget* parent = nullptr);

  QLineEdit* nameField() { return name_; }
  QToolButton* colorButton() { return color_; }
  // What a colour picked in the button's dialog does (the tests call it without the dialog);
  // an invalid colour goes back to the default.
  void chooseColor(const QColor& color);

 private:
  void refresh();  // the shown take's dancer (not QWidget::show)
  void editName();
  void pickColor();

  Document* document_;
  QLineEdit* name_;
  QToolButton* color_;
  QToolButton* defaultColor_;
};

}  // namespace chaoreo
