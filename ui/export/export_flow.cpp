#include "ui/export/export_flow.h"

#include <QCoreApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>

#include "core/io/bvh_writer.h"
#include "ui/document/document.h"
#include "ui/document/play_range.h"
#include "ui/export/export_dialog.h"
#include "ui/export/export_task.h"

namespace chaoreo {
namespace {
QString tr(const char* text) {
  return QCoreApplication::translate("ExportFlow", text);
}
}  // namespace

void exportFromDocument(QWidget* window, const Document& document, bool variation,
                        StatusReporter showStatus) {
  std::shared_ptr<const Clip> clip;
  ExportDialog::ClipFacts facts;
  if (variation) {
    if (document.activeVariation() < 0) {
      QMessageBox::information(window, tr("Export Variation"),
                               tr("Generate a variation first (Variation → Generate)."));
      return;
    }
    clip = document.playedVariation(document.activeVariation());
    facts.name = QString::fromStdString(clip->name);
    // The timeline's range is the whole variation.
    facts.playRange = playRangeOf({0, clip->motion.frameCount()});
  } else {
    const LoadedClip* active = document.activeClip();
    if (!active) {
      QMessageBox::information(window, tr("Export Clip"), tr("Open a clip first."));
      return;
    }
    clip = active->clip;
    facts.name = QString::fromStdString(clip->name);
    facts.playRange = document.playRange();
  }
  facts.frameCount = clip->motion.frameCount();
  facts.framesPerSecond = clip->motion.frameTime() > 0.0 ? 1.0 / clip->motion.frameTime() : 0.0;
  facts.folder = QSettings().value("export/folder").toString();
  ExportDialog dialog(facts, window);
  if (dialog.exec() != QDialog::Accepted) return;
  const QString path = dialog.path();
  QSettings().setValue("export/folder", QFileInfo(path).absolutePath());
  startExport(window, clip, path, dialog.options(),
              [window, showStatus](const ExportOutcome& outcome) {
                if (outcome.cancelled) {
                  showStatus(tr("Export cancelled; nothing was written"), 4000);
                } else if (!outcome.error.isEmpty()) {
                  QMessageBox::warning(window, tr("Could Not Export"), outcome.error);
                } else {
                  showStatus(outcome.summary, 6000);
                }
              });
}

void saveShownClipAsBvh(QWidget* window, const Document& document, StatusReporter showStatus) {
  const LoadedClip* active = document.activeClip();
  if (!active) return;
  const QString suggestion = QString::fromStdString(active->clip->name) + ".bvh";
  const QString path = QFileDialog::getSaveFileName(window, tr("Save Clip As BVH"), suggestion,
                                                    tr("BVH motion capture (*.bvh)"));
  if (path.isEmpty()) return;
  try {
    saveBvh(path.toStdString(), *active->clip);
    showStatus(tr("Saved %1").arg(path), 4000);
  } catch (const std::exception& error) {
    QMessageBox::warning(window, tr("Could Not Save"), QString::fromStdString(error.what()));
  }
}

}  // namespace chaoreo
