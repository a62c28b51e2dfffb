#include "ui/export/export_task.h"

#include <QFileInfo>
#include <QStringList>

#include "core/io/export_clip.h"
#include "ui/workflow/background_task.h"

namespace chaoreo {

BackgroundTask* startExport(QWidget* parent, std::shared_ptr<const Clip> clip, const QString& path,
                            const ExportOptions& options,
                            std::function<void(const ExportOutcome&)> done) {
  auto result = std::make_shared<ExportResult>();
  const std::filesystem::path target = path.toStdString();
  auto* task = new BackgroundTask(
      parent, QObject::tr("Exporting %1").arg(QFileInfo(path).fileName()),
      [clip, target, options, result](const Progress& progress) {
        *result = exportClip(*clip, target, options, progress);
      });
  QObject::connect(task, &BackgroundTask::finished, task,
                   [task, result, done](bool cancelled, const QString& error) {
                     ExportOutcome outcome{cancelled, error, {}};
                     if (!cancelled && error.isEmpty()) {
                       QStringList names;
                       for (const auto& file : result->files) {
                         names << QString::fromStdString(file.filename().string());
                       }
                       outcome.summary = QObject::tr("Exported %1 frames at %2 fps, %3 joints: %4")
                                             .arg(result->frames)
                                             .arg(result->framesPerSecond, 0, 'g', 4)
                                             .arg(result->joints)
                                             .arg(names.join(", "));
                     }
                     if (done) done(outcome);
                     task->deleteLater();
                   });
  task->start();
  return task;
}

}  // namespace chaoreo
