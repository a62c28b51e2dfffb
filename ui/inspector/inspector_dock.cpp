#include "ui/inspector/inspector_dock.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "ui/commands/set_capture_rate_command.h"
#include "ui/inspector/dancer_row.h"

namespace chaoreo {
namespace {

QLabel* valueLabel(QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}

}  // namespace

InspectorDock::InspectorDock(Document* document, ViewerWidget* viewer, QWidget* parent)
    : QDockWidget(tr("Inspector"), parent), document_(document), viewer_(viewer) {
  setObjectName("InspectorDock");
  auto* body = new QWidget;
  auto* column = new QVBoxLayout(body);
  column->setContentsMargins(8, 6, 8, 8);
  column->setSpacing(10);

  auto* clipBox = new QGroupBox(tr("Clip"), body);
  auto* clipForm = new QFormLayout(clipBox);
  clipForm->setRowWrapPolicy(QFormLayout::DontWrapRows);
  clipName_ = valueLabel(clipBox);
  clipName_->setObjectName("ClipNameLabel");
  clipFile_ = valueLabel(clipBox);
  clipTiming_ = valueLabel(clipBox);
  clipSkeleton_ = valueLabel(clipBox);
  clipWarnings_ = valueLabel(clipBox);
  clipForm->addRow(tr("Name"), clipName_);
  dancer_ = new DancerRow(document_, clipBox);
  clipForm->addRow(tr("Dancer"), dancer_);
  clipForm->addRow(tr("File"), clipFile_);
  clipForm->addRow(tr("Timing"), clipTiming_);
  // The salsa headers say 120 fps for a 60 fps capture: the dancer corrects it here.
  auto* rateRow = new QHBoxLayout;
  captureRate_ = new QDoubleSpinBox(clipBox);
  captureRate_->setObjectName("CaptureRateBox");
  captureRate_->setRange(1.0, kMaxCaptureFps);
  captureRate_->setDecimals(2);
  captureRate_->setSuffix(tr(" fps"));
  captureRate_->setKeyboardTracking(false);  // a typed rate is one edit, taken on Enter
  captureRate_->setToolTip(
      tr("The rate the take was captured at, when its file's header is wrong: every clock, the "
         "counts, playback and export follow it"));
  headerRate_ = new QToolButton(clipBox);
  headerRate_->setObjectName("HeaderRateButton");
  headerRate_->setToolTip(tr("Play the clip at the rate its file's header gives"));
  rateRow->addWidget(captureRate_, 1);
  rateRow->addWidget(headerRate_);
  clipForm->addRow(tr("Capture rate"), rateRow);
  clipForm->addRow(tr("Skeleton"), clipSkeleton_);
  clipForm->addRow(tr("Notes"), clipWarnings_);
  column->addWidget(clipBox);

  auto* jointBox = new QGroupBox(tr("Selected Joint"), body);
  auto* jointForm = new QFormLayout(jointBox);
  jointName_ = valueLabel(jointBox);
  jointName_->setObjectName("JointNameLabel");
  jointDetail_ = valueLabel(jointBox);
  jointForm->addRow(tr("Joint"), jointName_);
  jointForm->addRow(tr("Details"), jointDetail_);
  column->addWidget(jointBox);

  auto* displayBox = new QGroupBox(tr("Display"), body);
  auto* displayForm = new QFormLayout(displayBox);
  onion_ = new QCheckBox(tr("Onion skins"), displayBox);
  onionCount_ = new QSpinBox(displayBox);
  onionCount_->setRange(1, 30);
  onionCount_->setSuffix(tr(" each side"));
  onionStep_ = new QSpinBox(displayBox);
  onionStep_->setRange(1, 240);
  onionStep_->setSuffix(tr(" frames apart"));
  trail_ = new QCheckBox(tr("Floor trail of the root"), displayBox);
  follow_ = new QCheckBox(tr("Camera follows the dancer"), displayBox);
  sideBySide_ = new QCheckBox(tr("Compared clip stands beside"), displayBox);
  sideBySide_->setToolTip(tr("Off: both clips share one space (a couple dancing together)"));
  grid_ = new QCheckBox(tr("Ground grid"), displayBox);
  shadows_ = new QCheckBox(tr("Contact shadows"), displayBox);
  displayForm->addRow(onion_);
  displayForm->addRow(tr("Ghosts"), onionCount_);
  displayForm->addRow(tr("Spacing"), onionStep_);
  displayForm->addRow(trail_);
  displayForm->addRow(follow_);
  displayForm->addRow(sideBySide_);
  displayForm->addRow(grid_);
  displayForm->addRow(shadows_);
  column->addWidget(displayBox);
  column->addStretch(1);

  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(body);
  setWidget(scroll);

  for (QCheckBox* box : {onion_, trail_, follow_, sideBySide_, grid_, shadows_}) {
    connect(box, &QCheckBox::toggled, this, &InspectorDock::applyOptions);
  }
  for (QSpinBox* box : {onionCount_, onionStep_}) {
    connect(box, &QSpinBox::valueChanged, this, &InspectorDock::applyOptions);
  }
  connect(viewer_, &ViewerWidget::optionsChanged, this, &InspectorDock::showOptions);
  connect(viewer_, &ViewerWidget::jointPicked, this, &InspectorDock::showSelection);
  connect(document_, &Document::activeClipChanged, this, &InspectorDock::showClip);
  connect(document_, &Document::clipChanged, this, [this](int index) {
    if (index == document_->activeClipIndex() || index == rateClip()) showClip();
  });
  connect(captureRate_, &QDoubleSpinBox::valueChanged, this, &InspectorDock::editCaptureRate);
  connect(headerRate_, &QToolButton::clicked, this, [this] { editCaptureRate(0.0); });
  connect(document_, &Document::currentFrameChanged, this, &InspectorDock::showSelection);
  showClip();
  showOptions(viewer_->options());
}

int InspectorDock::rateClip() const {
  const int active = document_->activeClipIndex();
  if (active < 0 || !document_->isDerived(active)) return active;
  const int variation = document_->activeVariation();
  return variation >= 0 ? document_->variation(variation).variation.sourceClip : -1;
}

void InspectorDock::editCaptureRate(double framesPerSecond) {
  pushCaptureRateEdit(document_, rateClip(), framesPerSecond);
}

void InspectorDock::showClip() {
  const LoadedClip* loaded = document_->activeClip();
  const int rated = rateClip();
  {
    const QSignalBlocker block(captureRate_);
    captureRate_->setEnabled(rated >= 0);
    headerRate_->setEnabled(rated >= 0 && document_->captureRateOverride(rated) > 0.0);
    if (rated >= 0) {
      const double header = document_->headerFramesPerSecond(rated);
      const double overridden = document_->captureRateOverride(rated);
      captureRate_->setValue(overridden > 0.0 ? overridden : header);
      headerRate_->setText(tr("Header: %1").arg(header, 0, 'g', 5));
    } else {
      headerRate_->setText(tr("Header"));
    }
  }
  if (!loaded) {
    for (QLabel* label : {clipName_, clipFile_, clipTiming_, clipSkeleton_, clipWarnings_}) {
      label->setText(tr("–"));
    }
    showSelection();
    return;
  }
  const Clip& clip = *loaded->clip;
  clipName_->setText(QString::fromStdString(clip.name));
  const QFileInfo file(QString::fromStdString(clip.sourcePath));
  clipFile_->setText(file.fileName());
  clipFile_->setToolTip(file.absoluteFilePath());
  clipTiming_->setText(tr("%1 frames · %2 s · %3 fps")
                           .arg(clip.motion.frameCount())
                           .arg(clip.motion.duration(), 0, 'f', 2)
                           .arg(1.0 / document_->frameTime(), 0, 'f', 0));
  clipSkeleton_->setText(tr("%1 joints, %2 end sites, height %3")
                             .arg(clip.skeleton.jointCount())
                             .arg(clip.skeleton.endSites.size())
                             .arg(loaded->extent.bodyHeight, 0, 'g', 3));
  QStringList notes;
  for (const auto& warning : clip.warnings) notes << QString::fromStdString(warning);
  clipWarnings_->setText(notes.isEmpty() ? tr("none") : notes.join("\n"));
  showSelection();
}

void InspectorDock::showSelection() {
  const JointPick pick = viewer_->selection();
  const int clipIndex = pick.character == 0   ? document_->activeClipIndex()
                        : pick.character == 1 ? document_->compareClipIndex()
                                              : -1;
  if (clipIndex < 0 || pick.joint < 0) {
    jointName_->setText(tr("none — click a joint in the view"));
    jointDetail_->clear();
    return;
  }
  const Clip& clip = *document_->clip(clipIndex).clip;
  const Joint& joint = clip.skeleton.joints.at(static_cast<std::size_t>(pick.joint));
  jointName_->setText(QString::fromStdString(joint.name));
  const QString parent =
      joint.parent >= 0 ? QString::fromStdString(
                              clip.skeleton.joints[static_cast<std::size_t>(joint.parent)].name)
                        : tr("(root)");
  const BodyPose pose = bodyPoseAt(clip, document_->currentFrame());
  const glm::vec3 p = pose.joints.at(static_cast<std::size_t>(pick.joint));
  // Vocabulary state appears here once a grammar model is loaded (later work).
  jointDetail_->setText(tr("parent %1\nworld position %2, %3, %4")
                            .arg(parent)
                            .arg(p.x, 0, 'f', 3)
                            .arg(p.y, 0, 'f', 3)
                            .arg(p.z, 0, 'f', 3));
}

void InspectorDock::showOptions(const ViewOptions& options) {
  const QSignalBlocker blocks[] = {QSignalBlocker(onion_),     QSignalBlocker(onionCount_),
                                   QSignalBlocker(onionStep_), QSignalBlocker(trail_),
                                   QSignalBlocker(follow_),    QSignalBlocker(sideBySide_),
                                   QSignalBlocker(grid_),      QSignalBlocker(shadows_)};
  onion_->setChecked(options.onionSkins);
  onionCount_->setValue(options.onionCount);
  onionStep_->setValue(options.onionStep);
  onionCount_->setEnabled(options.onionSkins);
  onionStep_->setEnabled(options.onionSkins);
  trail_->setChecked(options.showTrail);
  follow_->setChecked(options.followRoot);
  sideBySide_->setChecked(options.sideBySide);
  grid_->setChecked(options.showGrid);
  shadows_->setChecked(options.showShadows);
}

void InspectorDock::applyOptions() {
  ViewOptions options = viewer_->options();
  options.onionSkins = onion_->isChecked();
  options.onionCount = onionCount_->value();
  options.onionStep = onionStep_->value();
  options.showTrail = trail_->isChecked();
  options.followRoot = follow_->isChecked();
  options.sideBySide = sideBySide_->isChecked();
  options.showGrid = grid_->isChecked();
  options.showShadows = shadows_->isChecked();
  viewer_->setOptions(options);
  onionCount_->setEnabled(options.onionSkins);
  onionStep_->setEnabled(options.onionSkins);
}

}  // namespace chaoreo
