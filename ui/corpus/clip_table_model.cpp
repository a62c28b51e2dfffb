#include "ui/corpus/clip_table_model.h"

#include <QFileInfo>
#include <QFont>

#include "core/project/project.h"
#include "ui/commands/change_training_set_command.h"
#include "ui/commands/set_capture_rate_command.h"

namespace chaoreo {

ClipTableModel::ClipTableModel(Document* document, QObject* parent)
    : QAbstractTableModel(parent), document_(document) {
  connect(document_, &Document::clipAdded, this, [this](int index) {
    beginInsertRows({}, index, index);
    endInsertRows();
  });
  auto rowChanged = [this](int index) {
    if (index >= 0) emit dataChanged(this->index(index, 0), this->index(index, ColumnCount - 1));
  };
  connect(document_, &Document::clipChanged, this, rowChanged);
  connect(document_, &Document::aboutToClear, this, [this] { beginResetModel(); });
  connect(document_, &Document::cleared, this, [this] { endResetModel(); });
  // The active and compared clips are shown in bold / italic: repaint every row.
  auto allChanged = [this] {
    if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
  };
  connect(document_, &Document::activeClipChanged, this, allChanged);
  connect(document_, &Document::compareClipChanged, this, allChanged);
}

int ClipTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : document_->clipCount();
}

int ClipTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant ClipTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= document_->clipCount()) return {};
  const LoadedClip& loaded = document_->clip(index.row());
  const Clip& clip = *loaded.clip;
  const double seconds = clip.motion.frameCount() * clip.motion.frameTime();
  if (role == Qt::CheckStateRole && index.column() == Training &&
      document_->isDerived(index.row())) {
    return {};
  }
  if (role == Qt::CheckStateRole && index.column() == Training) {
    return document_->isTraining(index.row()) ? Qt::Checked : Qt::Unchecked;
  }
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case Name:
        return QString::fromStdString(clip.name);
      case Frames:
        return clip.motion.frameCount();
      case Duration:
        return QString("%1 s").arg(seconds, 0, 'f', 1);
      case FrameRate:
        // 4 significant digits: 120, 59.94, 29.97 (NTSC rates must not read as 60 or 30).
        return clip.motion.frameTime() > 0 ? QString::number(1.0 / clip.motion.frameTime(), 'g', 4)
                                           : QString("–");
      case Skeleton:
        return clip.skeleton.jointCount();
      default:
        return {};
    }
  }
  if (role == Qt::EditRole && index.column() == FrameRate && clip.motion.frameTime() > 0) {
    return 1.0 / clip.motion.frameTime();
  }
  if (role == Qt::ToolTipRole && index.column() == FrameRate) return rateToolTip(index.row());
  if (role == Qt::TextAlignmentRole && index.column() >= Frames) {
    return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
  }
  if (role == Qt::ToolTipRole) {
    QString tip = QString::fromStdString(clip.sourcePath);
    for (const auto& warning : clip.warnings) tip += "\n• " + QString::fromStdString(warning);
    return tip;
  }
  if (role == Qt::FontRole) {
    QFont font;
    font.setBold(index.row() == document_->activeClipIndex());
    font.setItalic(index.row() == document_->compareClipIndex());
    return font;
  }
  if (role == Qt::UserRole) return QString::fromStdString(clip.sourcePath);
  return {};
}

QVariant ClipTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::ToolTipRole && section == Training) {
    return tr("Marked clips form the training corpus the grammar is learnt from");
  }
  if (role == Qt::ToolTipRole && section == FrameRate) {
    return tr(
        "The rate the clip plays at. A wrong header (the CMU salsa takes say 120 for a "
        "60 fps capture) is corrected here: select the clip, then click its rate or "
        "press F2");
  }
  if (role != Qt::DisplayRole) return {};
  switch (section) {
    case Training:
      return tr("Train");
    case Name:
      return tr("Clip");
    case Frames:
      return tr("Frames");
    case Duration:
      return tr("Length");
    case FrameRate:
      return tr("fps");
    case Skeleton:
      return tr("Joints");
    default:
      return {};
  }
}

Qt::ItemFlags ClipTableModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags flags = QAbstractTableModel::flags(index);
  // A generated variation is the editor's output, not capture: it cannot train the grammar.
  if (index.column() == Training && !document_->isDerived(index.row())) {
    flags |= Qt::ItemIsUserCheckable;
  }
  // A variation plays at its source clip's rate: that one is corrected, not the variation.
  if (index.column() == FrameRate && !document_->isDerived(index.row())) {
    flags |= Qt::ItemIsEditable;
  }
  return flags;
}

bool ClipTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid()) return false;
  if (index.column() == FrameRate && role == Qt::EditRole) {
    bool number = false;
    const double framesPerSecond = value.toDouble(&number);
    if (!number || !(framesPerSecond >= 1.0 && framesPerSecond <= kMaxCaptureFps)) return false;
    pushCaptureRateEdit(document_, index.row(), framesPerSecond);
    return true;
  }
  if (index.column() != Training || role != Qt::CheckStateRole) return false;
  const bool training = value.toInt() == Qt::Checked;
  if (training == document_->isTraining(index.row())) return false;
  document_->undoStack()->push(new ChangeTrainingSetCommand(document_, index.row(), training));
  return true;
}

QString ClipTableModel::rateToolTip(int row) const {
  if (document_->isDerived(row)) return tr("A variation plays at its source clip's rate");
  const double header = document_->headerFramesPerSecond(row);
  const double corrected = document_->captureRateOverride(row);
  if (corrected > 0.0) {
    return tr("Corrected to %1 fps; the file's header says %2 fps")
        .arg(corrected, 0, 'g', 6)
        .arg(header, 0, 'g', 6);
  }
  return tr("%1 fps, as the file's header says. Click the selected clip's rate or press F2 "
            "to correct it")
      .arg(header, 0, 'g', 6);
}

}  // namespace chaoreo
