#pragma once
// The editor of the Corpus table's fps column: a number field over the narrow cell, bounded to
// the rates a project may store (1..kMaxCaptureFps), so a typed rate can be any capture's.
// (Qt's default double editor allows any value with no bounds worth showing.)

#include <QStyledItemDelegate>

namespace chaoreo {

class CaptureRateDelegate : public QStyledItemDelegate {
  Q_OBJECT

 public:
  using QStyledItemDelegate::QStyledItemDelegate;

  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                        const QModelIndex& index) const override;
};

}  // namespace chaoreo
