#pragma once
// File -> Export: where to write the shown clip and how. The format follows the file's
// extension (.bvh, .gltf, .glb), and the options a format cannot use are disabled: a rotation
// order is BVH only, the capsule mesh glTF only (core/io/export_options.h).

#include <QDialog>
#include <QString>

#include "core/io/export_options.h"
#include "ui/document/play_range.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;

namespace chaoreo {

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  // What the dialog needs to know of the clip being exported.
  struct ClipFacts {
    QString name;
    int frameCount = 0;
    double framesPerSecond = 0.0;
    PlayRange playRange;  // the timeline's in/out range, inclusive
    QString folder;       // where the file dialog starts
  };

  ExportDialog(const ClipFacts& facts, QWidget* parent = nullptr);

  QString path() const;
  void setPath(const QString& path);
  ExportOptions options() const;
  // Empty when path() and options() can be exported; else why not, for the user.
  QString problem() const;

 private:
  void browse();
  void updateForFormat();

  ClipFacts facts_;
  QLineEdit* path_ = nullptr;
  QRadioButton* wholeClip_ = nullptr;
  QRadioButton* playRange_ = nullptr;
  QCheckBox* resample_ = nullptr;
  QDoubleSpinBox* framesPerSecond_ = nullptr;
  QDoubleSpinBox* scale_ = nullptr;
  QComboBox* upAxis_ = nullptr;
  QComboBox* rotationOrder_ = nullptr;
  QCheckBox* mesh_ = nullptr;
  QLabel* problem_ = nullptr;
  QPushButton* exportButton_ = nullptr;
};

}  // namespace chaoreo
