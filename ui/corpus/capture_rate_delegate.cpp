#include "ui/corpus/capture_rate_delegate.h"

#include <QDoubleSpinBox>

#include "core/project/project.h"

namespace chaoreo {

QWidget* CaptureRateDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem&,
                                           const QModelIndex&) const {
  auto* box = new QDoubleSpinBox(parent);
  box->setObjectName("CorpusCaptureRateEditor");
  box->setRange(1.0, kMaxCaptureFps);
  box->setDecimals(2);
  box->setFrame(false);
  // The cell is narrow and its header already says fps: the digits need all of it.
  box->setButtonSymbols(QAbstractSpinBox::NoButtons);
  box->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return box;
}

}  // namespace chaoreo
