#pragma once
// File -> Export Video: where to write the playblast and how: size, frame rate, which
// frames, whether the camera frames and follows the dancer, quality. The render itself is
// ui/export/video_export_task.h.

#include <QDialog>
#include <QSize>
#include <QString>

#include "ui/document/play_range.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace chaoreo {

struct VideoExportChoice {
  QSize size{1280, 720};
  double framesPerSecond = 30.0;
  PlayRange range;           // frames of the shown clip, inclusive
  bool frameDancers = true;  // frame them at the first frame; off: the view's camera as it is
  bool followDancer = true;
  int quality = 20;  // x264 CRF
};

class VideoExportDialog : public QDialog {
  Q_OBJECT

 public:
  struct ClipFacts {
    QString name;
    int frameCount = 0;
    double framesPerSecond = 0.0;
    PlayRange playRange;  // the timeline's in/out range, inclusive
    QSize viewSize;       // the 3D view's size now (one of the size choices)
    QString folder;       // where the file dialog starts
    QString soundName;    // the project's sound track, empty when there is none
  };

  VideoExportDialog(const ClipFacts& facts, QWidget* parent = nullptr);

  QString path() const;
  void setPath(const QString& path);
  VideoExportChoice choice() const;
  // Empty when path() and choice() can be rendered; else why not, for the user.
  QString problem() const;

 private:
  void browse();
  void update();

  ClipFacts facts_;
  QLineEdit* path_ = nullptr;
  QComboBox* size_ = nullptr;
  QSpinBox* width_ = nullptr;
  QSpinBox* height_ = nullptr;
  QDoubleSpinBox* framesPerSecond_ = nullptr;
  QRadioButton* wholeClip_ = nullptr;
  QRadioButton* playRange_ = nullptr;
  QCheckBox* frameDancers_ = nullptr;
  QCheckBox* follow_ = nullptr;
  QSpinBox* quality_ = nullptr;
  QLabel* summary_ = nullptr;
  QLabel* problem_ = nullptr;
  QPushButton* exportButton_ = nullptr;
};

}  // namespace chaoreo
