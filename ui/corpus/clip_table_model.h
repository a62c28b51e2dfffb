#pragma once
// The open clips as a table for the corpus browser: training mark, name, frames, duration,
// frame rate, skeleton. The training column is checkable and the frame rate editable (a wrong
// header corrected); each change pushes one command.

#include <QAbstractTableModel>

#include "ui/document/document.h"

namespace chaoreo {

class ClipTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { Training, Name, Frames, Duration, FrameRate, Skeleton, ColumnCount };

  explicit ClipTableModel(Document* document, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;

 private:
  QString rateToolTip(int row) const;

  Document* document_;
};

}  // namespace chaoreo
