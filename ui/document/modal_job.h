#pragma once
// One piece of file work the caller must wait for (a project's save or open) run on a pool
// thread while the GUI thread keeps painting: the caller stays synchronous (save() still
// answers true or false) but the window never freezes. Until the progress dialog appears
// (after a short delay, so quick work shows none) input to the application is held back — Qt
// keeps it and delivers it afterwards — so nothing edits the document the work reads; once it
// appears, the window-modal dialog blocks the window, and its Cancel (where the work allows
// it) sets the flag the work sees through Progress::check().
//
// `work` must not touch the Document or any widget: it gets copies (or immutable shared
// objects) and returns its result through what it captures. runModalJob returns only when the
// work has ended, so the work may capture the caller's locals by reference.

#include <QString>
#include <functional>

#include "core/util/progress.h"

class QWidget;

namespace chaoreo {

struct ModalJobOptions {
  QString label;             // what the dialog says ("Saving two-takes.chaoreo")
  bool cancellable = false;  // a Cancel button; the work must call Progress::check()
  int dialogDelayMs = 400;
};

// Runs `work` to its end on a pool thread. Rethrows on this thread what the work threw
// (Cancelled after the user cancelled). `dialogParent` may be null (no dialog is shown).
void runModalJob(QWidget* dialogParent, const ModalJobOptions& options,
                 const std::function<void(const Progress&)>& work);

}  // namespace chaoreo
