#include "ui/export/export_dialog.h"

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
#include <QVBoxLayout>

#include "ui/document/play_range.h"

namespace chaoreo {
namespace {

enum class FileKind { Bvh, Gltf, Unknown };

FileKind kindOf(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == "bvh") return FileKind::Bvh;
  if (suffix == "gltf" || suffix == "glb") return FileKind::Gltf;
  return FileKind::Unknown;
}

const char* const kRotationOrders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};

}  // namespace

ExportDialog::ExportDialog(const ClipFacts& facts, QWidget* parent)
    : QDialog(parent), facts_(facts) {
  setWindowTitle(tr("Export %1").arg(facts.name));
  setObjectName("ExportDialog");

  path_ = new QLineEdit(this);
  path_->setObjectName("exportPath");
  path_->setMinimumWidth(360);
  auto* browse = new QPushButton(tr("Browse…"), this);
  auto* pathRow = new QHBoxLayout;
  pathRow->addWidget(path_, 1);
  pathRow->addWidget(browse);

  wholeClip_ = new QRadioButton(tr("Whole clip (frames 0–%1)").arg(facts.frameCount - 1), this);
  playRange_ = new QRadioButton(
      tr("In/out range (frames %1–%2)").arg(facts.playRange.in).arg(facts.playRange.out), this);
  playRange_->setObjectName("exportPlayRange");
  const bool hasRange = facts.playRange.in > 0 || facts.playRange.out < facts.frameCount - 1;
  (hasRange ? playRange_ : wholeClip_)->setChecked(true);
  playRange_->setEnabled(hasRange);
  auto* rangeBox = new QVBoxLayout;
  rangeBox->addWidget(wholeClip_);
  rangeBox->addWidget(playRange_);

  resample_ = new QCheckBox(tr("Resample to"), this);
  resample_->setObjectName("exportResample");
  framesPerSecond_ = new QDoubleSpinBox(this);
  framesPerSecond_->setObjectName("exportFps");
  framesPerSecond_->setRange(1.0, 1000.0);
  framesPerSecond_->setDecimals(2);
  framesPerSecond_->setSuffix(tr(" fps"));
  framesPerSecond_->setValue(facts.framesPerSecond > 0.0 ? facts.framesPerSecond : 30.0);
  framesPerSecond_->setEnabled(false);
  auto* rateRow = new QHBoxLayout;
  rateRow->addWidget(resample_);
  rateRow->addWidget(framesPerSecond_);
  rateRow->addWidget(
      new QLabel(tr("(source: %1 fps)").arg(facts.framesPerSecond, 0, 'f', 2), this));
  rateRow->addStretch();

  scale_ = new QDoubleSpinBox(this);
  scale_->setObjectName("exportScale");
  scale_->setRange(0.0001, 10000.0);
  scale_->setDecimals(4);
  scale_->setValue(1.0);
  scale_->setToolTip(tr("Multiplies every length, e.g. 0.01 to turn centimetres into metres"));

  upAxis_ = new QComboBox(this);
  upAxis_->setObjectName("exportUpAxis");
  upAxis_->addItem(tr("Y is up (as the file)"), static_cast<int>(UpAxis::Y));
  upAxis_->addItem(tr("Z is up (turn to Y-up)"), static_cast<int>(UpAxis::Z));

  rotationOrder_ = new QComboBox(this);
  rotationOrder_->setObjectName("exportRotationOrder");
  rotationOrder_->addItem(tr("Keep each joint's order"));
  for (const char* order : kRotationOrders) rotationOrder_->addItem(QString::fromLatin1(order));

  mesh_ = new QCheckBox(tr("Add a capsule mesh so viewers show a figure"), this);
  mesh_->setObjectName("exportMesh");

  problem_ = new QLabel(this);
  problem_->setObjectName("exportProblem");
  problem_->setStyleSheet("color: #e0805a");
  problem_->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow(tr("File:"), pathRow);
  form->addRow(tr("Frames:"), rangeBox);
  form->addRow(tr("Frame rate:"), rateRow);
  form->addRow(tr("Scale:"), scale_);
  form->addRow(tr("Source up axis:"), upAxis_);
  form->addRow(tr("BVH rotation order:"), rotationOrder_);
  form->addRow(tr("glTF:"), mesh_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  exportButton_ = buttons->button(QDialogButtonBox::Ok);
  exportButton_->setText(tr("Export"));

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(problem_);
  layout->addWidget(buttons);

  connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
  connect(path_, &QLineEdit::textChanged, this, &ExportDialog::updateForFormat);
  connect(resample_, &QCheckBox::toggled, framesPerSecond_, &QWidget::setEnabled);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  const QString folder = facts.folder.isEmpty() ? QDir::homePath() : facts.folder;
  setPath(QDir(folder).filePath(facts.name + ".glb"));
}

QString ExportDialog::path() const {
  return path_->text().trimmed();
}

void ExportDialog::setPath(const QString& path) {
  path_->setText(path);
  updateForFormat();
}

ExportOptions ExportDialog::options() const {
  ExportOptions options;
  if (playRange_->isChecked()) {
    options.range = playedSpan(facts_.playRange);
  }
  if (resample_->isChecked()) options.framesPerSecond = framesPerSecond_->value();
  options.scale = scale_->value();
  options.sourceUp = static_cast<UpAxis>(upAxis_->currentData().toInt());
  const FileKind kind = kindOf(path());
  if (kind == FileKind::Bvh && rotationOrder_->currentIndex() > 0) {
    options.rotationOrder = rotationOrder_->currentText().toStdString();
  }
  options.mesh = kind == FileKind::Gltf && mesh_->isChecked();
  return options;
}

QString ExportDialog::problem() const {
  if (path().isEmpty()) return tr("Choose a file to export to.");
  if (kindOf(path()) == FileKind::Unknown) {
    return tr("Chaoreo exports .bvh, .gltf and .glb; the file name decides the format.");
  }
  const QFileInfo folder(QFileInfo(path()).absolutePath());
  if (!folder.isDir()) return tr("The folder %1 does not exist.").arg(folder.filePath());
  return {};
}

void ExportDialog::browse() {
  const QString chosen = QFileDialog::getSaveFileName(
      this, tr("Export To"), path(),
      tr("glTF binary (*.glb);;glTF with .bin (*.gltf);;BVH motion capture (*.bvh)"));
  if (!chosen.isEmpty()) setPath(chosen);
}

void ExportDialog::updateForFormat() {
  const FileKind kind = kindOf(path());
  rotationOrder_->setEnabled(kind == FileKind::Bvh);
  mesh_->setEnabled(kind == FileKind::Gltf);
  const QString why = problem();
  problem_->setText(why);
  problem_->setVisible(!why.isEmpty());
  exportButton_->setEnabled(why.isEmpty());
}

}  // namespace chaoreo
