#include "ui/document/cut_clip_question.h"

#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>

#include "core/io/cut_motion_error.h"

namespace chaoreo {

void askToOpenCutClip(QWidget* parent, const LoadedClip& clip, std::function<void()> open,
                      std::function<void()> decline) {
  const Clip& c = *clip.clip;
  QString found;
  for (const std::string& w : c.warnings) {
    if (w.find(kMotionBlockCutShort) != std::string::npos) found = QString::fromStdString(w);
  }
  const int frames = c.motion.frameCount();
  auto* box = new QMessageBox(
      QMessageBox::Question, QObject::tr("File Cut Short"),
      QObject::tr("%1 ends inside a frame: the file is cut short.\n\nOpen its %2 complete frames?")
          .arg(QFileInfo(QString::fromStdString(c.sourcePath)).fileName())
          .arg(frames),
      QMessageBox::NoButton, parent);
  box->setObjectName("CutShortDialog");
  box->setInformativeText(found);
  QPushButton* openButton =
      box->addButton(QObject::tr("Open %1 Frames").arg(frames), QMessageBox::AcceptRole);
  openButton->setObjectName("OpenCompleteFramesButton");
  box->addButton(QMessageBox::Cancel);
  box->setDefaultButton(openButton);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::WindowModal);
  QObject::connect(box, &QMessageBox::finished, box,
                   [box, openButton, open = std::move(open), decline = std::move(decline)] {
                     if (box->clickedButton() == openButton) {
                       open();
                     } else {
                       decline();
                     }
                   });
  box->open();
}

}  // namespace chaoreo
