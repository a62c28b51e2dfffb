#pragma once
// One export run off the GUI thread: a progress dialog with Cancel (BackgroundTask), and on
// the GUI thread a summary for the status bar or the error to show. The clip is shared, not
// copied, so the user can go on editing while it is written.

#include <QString>
#include <functional>
#include <memory>

#include "core/io/export_options.h"
#include "core/motion/motion.h"

class QWidget;

namespace chaoreo {

class BackgroundTask;

struct ExportOutcome {
  bool cancelled = false;
  QString error;    // non-empty when the export failed (names the file and the problem)
  QString summary;  // what was written, for the status bar
};

// The task deletes itself after `done` ran; the returned pointer is for tests to wait on.
BackgroundTask* startExport(QWidget* parent, std::shared_ptr<const Clip> clip, const QString& path,
                            const ExportOptions& options,
                            std::function<void(const ExportOutcome&)> done);

}  // namespace chaoreo
