#include "ui/export/video_export_action.h"

#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>

#include "ui/document/document.h"
#include "ui/export/video_export_dialog.h"
#include "ui/export/video_export_task.h"
#include "ui/export/video_sound.h"
#include "ui/viewer/scene_builder.h"
#include "ui/viewer/viewer_widget.h"

namespace chaoreo {

VideoExportTask* exportVideoOfView(QWidget* parent, const Document& document, ViewerWidget& viewer,
                                   const std::function<void(const QString&)>& status) {
  const LoadedClip* active = document.activeClip();
  if (!active) {
    QMessageBox::information(parent, QObject::tr("Export Video"),
                             QObject::tr("Open a clip first."));
    return nullptr;
  }
  VideoExportDialog::ClipFacts facts;
  facts.name = QString::fromStdString(active->clip->name);
  facts.frameCount = active->clip->motion.frameCount();
  facts.framesPerSecond = document.frameTime() > 0.0 ? 1.0 / document.frameTime() : 0.0;
  facts.playRange = document.playRange();
  facts.viewSize = viewer.size();
  facts.folder = QSettings().value("export/videoFolder").toString();
  // The project's music is muxed in when its file is there (a missing one: a silent video).
  facts.soundName = QFileInfo(videoSoundOf(document, facts.playRange).file).fileName();
  VideoExportDialog dialog(facts, parent);
  if (dialog.exec() != QDialog::Accepted) return nullptr;

  VideoExportRequest request;
  request.clips.push_back(*active);
  request.colors.push_back(dancerSceneColor(document, document.activeClipIndex()));
  if (document.compareClipIndex() >= 0) {
    request.clips.push_back(document.clip(document.compareClipIndex()));
    request.colors.push_back(dancerSceneColor(document, document.compareClipIndex()));
  }
  request.frameTime = document.frameTime();
  request.look = sceneLook(viewer.options());
  request.camera = viewer.camera();
  request.choice = dialog.choice();
  request.path = dialog.path();
  const VideoSound sound = videoSoundOf(document, request.choice.range);
  request.soundFile = sound.file;
  request.soundStartSeconds = sound.startSeconds;
  QSettings().setValue("export/videoFolder", QFileInfo(request.path).absolutePath());
  return startVideoExport(
      parent, std::move(request), [parent, status](const ExportOutcome& outcome) {
        if (outcome.cancelled) {
          status(QObject::tr("Video export cancelled; nothing was written"));
        } else if (!outcome.error.isEmpty()) {
          QMessageBox::warning(parent, QObject::tr("Could Not Export Video"), outcome.error);
        } else {
          status(outcome.summary);
        }
      });
}

}  // namespace chaoreo
