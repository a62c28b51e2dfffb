#include "ui/export/video_export_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>

namespace chaoreo {
namespace {

int evenDown(int value) {
  return std::max(16, value - value % 2);
}

}  // namespace

VideoExportDialog::VideoExportDialog(const ClipFacts& facts, QWidget* parent)
    : QDialog(parent), facts_(facts) {
  setWindowTitle(tr("Export Video of %1").arg(facts.name));
  setObjectName("VideoExportDialog");

  path_ = new QLineEdit(this);
  path_->setObjectName("videoPath");
  path_->setMinimumWidth(360);
  auto* browse = new QPushButton(tr("Browse…"), this);
  auto* pathRow = new QHBoxLayout;
  pathRow->addWidget(path_, 1);
  pathRow->addWidget(browse);

  size_ = new QComboBox(this);
  size_->setObjectName("videoSize");
  const QSize view(evenDown(facts.viewSize.width()), evenDown(facts.viewSize.height()));
  for (const QSize& s : {QSize(1280, 720), QSize(1920, 1080), QSize(854, 480), QSize(1080, 1080),
                         QSize(720, 1280)}) {
    size_->addItem(tr("%1 × %2").arg(s.width()).arg(s.height()), s);
  }
  if (!facts.viewSize.isEmpty()) {
    size_->addItem(tr("As the 3D view (%1 × %2)").arg(view.width()).arg(view.height()), view);
  }
  size_->addItem(tr("Custom"), QSize());
  width_ = new QSpinBox(this);
  width_->setObjectName("videoWidth");
  height_ = new QSpinBox(this);
  height_->setObjectName("videoHeight");
  for (QSpinBox* box : {width_, height_}) {
    box->setRange(16, 4096);
    box->setSingleStep(2);
    box->setSuffix(tr(" px"));
  }
  width_->setValue(1280);
  height_->setValue(720);
  auto* sizeRow = new QHBoxLayout;
  sizeRow->addWidget(size_, 1);
  sizeRow->addWidget(width_);
  sizeRow->addWidget(new QLabel("×", this));
  sizeRow->addWidget(height_);

  framesPerSecond_ = new QDoubleSpinBox(this);
  framesPerSecond_->setObjectName("videoFps");
  framesPerSecond_->setRange(1.0, 240.0);
  framesPerSecond_->setDecimals(3);
  framesPerSecond_->setValue(30.0);
  framesPerSecond_->setSuffix(tr(" fps"));

  wholeClip_ = new QRadioButton(tr("Whole clip (frames 0–%1)").arg(facts.frameCount - 1), this);
  wholeClip_->setObjectName("videoWholeClip");
  playRange_ = new QRadioButton(
      tr("In/out range (frames %1–%2)").arg(facts.playRange.in).arg(facts.playRange.out), this);
  playRange_->setObjectName("videoPlayRange");
  const bool hasRange = facts.playRange.in > 0 || facts.playRange.out < facts.frameCount - 1;
  (hasRange ? playRange_ : wholeClip_)->setChecked(true);
  playRange_->setEnabled(hasRange);
  auto* rangeBox = new QVBoxLayout;
  rangeBox->addWidget(wholeClip_);
  rangeBox->addWidget(playRange_);

  frameDancers_ = new QCheckBox(tr("Frame the dancers at the first frame"), this);
  frameDancers_->setObjectName("videoFrameDancers");
  frameDancers_->setChecked(true);
  frameDancers_->setToolTip(tr("Off: the 3D view's camera exactly as it is now"));
  follow_ = new QCheckBox(tr("Follow the dancer across the floor"), this);
  follow_->setObjectName("videoFollow");
  follow_->setChecked(true);
  quality_ = new QSpinBox(this);
  quality_->setObjectName("videoQuality");
  quality_->setRange(0, 51);
  quality_->setValue(20);
  quality_->setToolTip(
      tr("H.264 constant quality (CRF): lower is better and larger; "
         "18–23 look clean, 0 is lossless"));

  auto* sound = new QLabel(facts.soundName.isEmpty() ? tr("none (the project has no sound track)")
                                                     : tr("%1, muxed in").arg(facts.soundName),
                           this);
  sound->setObjectName("videoSound");
  summary_ = new QLabel(this);
  summary_->setObjectName("videoSummary");
  problem_ = new QLabel(this);
  problem_->setObjectName("videoProblem");
  problem_->setStyleSheet("color: #e8796e");
  problem_->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow(tr("File:"), pathRow);
  form->addRow(tr("Size:"), sizeRow);
  form->addRow(tr("Frame rate:"), framesPerSecond_);
  form->addRow(tr("Frames:"), rangeBox);
  form->addRow(tr("Camera:"), frameDancers_);
  form->addRow(QString(), follow_);
  form->addRow(tr("Quality:"), quality_);
  form->addRow(tr("Sound:"), sound);
  form->addRow(QString(), summary_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
  exportButton_ = buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole);
  exportButton_->setObjectName("videoExportButton");
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(problem_);
  layout->addWidget(buttons);

  connect(browse, &QPushButton::clicked, this, &VideoExportDialog::browse);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    if (problem().isEmpty()) accept();
  });
  connect(path_, &QLineEdit::textChanged, this, &VideoExportDialog::update);
  connect(size_, &QComboBox::currentIndexChanged, this, [this] {
    const QSize chosen = size_->currentData().toSize();
    if (chosen.isValid()) {
      width_->setValue(chosen.width());
      height_->setValue(chosen.height());
    }
    update();
  });
  for (QSpinBox* box : {width_, height_, quality_}) {
    connect(box, &QSpinBox::valueChanged, this, &VideoExportDialog::update);
  }
  connect(framesPerSecond_, &QDoubleSpinBox::valueChanged, this, &VideoExportDialog::update);
  connect(playRange_, &QRadioButton::toggled, this, &VideoExportDialog::update);

  const QString folder = facts.folder.isEmpty() ? QDir::homePath() : facts.folder;
  setPath(QDir(folder).filePath(facts.name + ".mp4"));
  update();
}

QString VideoExportDialog::path() const {
  return path_->text().trimmed();
}

void VideoExportDialog::setPath(const QString& path) {
  path_->setText(path);
}

VideoExportChoice VideoExportDialog::choice() const {
  VideoExportChoice c;
  c.size = QSize(width_->value(), height_->value());
  c.framesPerSecond = framesPerSecond_->value();
  c.range = playRange_->isChecked() ? facts_.playRange : PlayRange{0, facts_.frameCount - 1};
  c.frameDancers = frameDancers_->isChecked();
  c.followDancer = follow_->isChecked();
  c.quality = quality_->value();
  return c;
}

QString VideoExportDialog::problem() const {
  const QString file = path();
  if (file.isEmpty()) return tr("Choose a file to write.");
  if (QFileInfo(file).suffix().toLower() != "mp4") return tr("The file must end in .mp4.");
  if (!QFileInfo(QFileInfo(file).absolutePath()).isDir()) {
    return tr("The folder %1 does not exist.").arg(QFileInfo(file).absolutePath());
  }
  const VideoExportChoice c = choice();
  if (c.size.width() % 2 || c.size.height() % 2) {
    return tr("Width and height must be even (H.264 needs it).");
  }
  if (c.range.out < c.range.in) return tr("The range has no frames.");
  return {};
}

void VideoExportDialog::browse() {
  const QString chosen =
      QFileDialog::getSaveFileName(this, tr("Export Video"), path(), tr("MP4 video (*.mp4)"));
  if (!chosen.isEmpty())
    setPath(chosen.endsWith(".mp4", Qt::CaseInsensitive) ? chosen : chosen + ".mp4");
}

void VideoExportDialog::update() {
  const bool custom = !size_->currentData().toSize().isValid();
  width_->setEnabled(custom);
  height_->setEnabled(custom);
  const VideoExportChoice c = choice();
  const double seconds =
      facts_.framesPerSecond > 0.0 ? (c.range.out - c.range.in + 1) / facts_.framesPerSecond : 0.0;
  summary_->setText(tr("%1 s of video, %2 frames")
                        .arg(seconds, 0, 'f', 2)
                        .arg(std::max(1L, std::lround(seconds * c.framesPerSecond))));
  const QString why = problem();
  problem_->setText(why);
  problem_->setVisible(!why.isEmpty());
  exportButton_->setEnabled(why.isEmpty());
}

}  // namespace chaoreo
