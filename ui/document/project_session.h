#pragma once
// The Document's load and save: the whole document (clips, training corpus marks, grammar
// model, parameters, variations and their fills, view state) saved to and opened from a
// project file (core/project/project_file.h, atomic), autosaved every few minutes, and
// recovered after a crash. The file name and the modified flag are the document's; this class
// keeps only the autosave timer and whether the last autosave is current.
//
// Questions to the user (where is this clip? recover this autosave?) and error messages go
// through `Prompts`, dialogs by default, so tests and scripts can answer them.

#include <QFuture>
#include <QObject>
#include <QString>
#include <QTimer>
#include <filesystem>
#include <functional>

#include "core/project/autosave.h"
#include "core/project/clip_relocation.h"
#include "core/project/project.h"
#include "core/util/progress.h"
#include "ui/document/document.h"

class QWidget;

namespace chaoreo {

class ProjectSession : public QObject {
  Q_OBJECT

 public:
  struct Prompts {
    // Where the missing clip is now; "" gives up opening the project.
    std::function<QString(const MissingClip& missing)> locateClip;
    // Where the missing sound track is now; "" opens the project without its sound (the
    // beats and counts stay, the file name is kept for a later save).
    std::function<QString(const std::filesystem::path& missing)> locateSoundTrack;
    // Whether to restore this autosave.
    std::function<bool(const RecoveryCandidate& candidate)> offerRecovery;
    std::function<void(const QString& title, const QString& message)> showError;
  };

  ProjectSession(Document* document, QWidget* window);
  ~ProjectSession() override;  // waits for an autosave being written

  Prompts& prompts() { return prompts_; }
  // The document as a project (paths absolute; the model path "" if not saved anywhere yet).
  Project capture() const;

  // Each returns false after telling the user why (through Prompts::showError); a failed or
  // cancelled open changes nothing. The file work runs off the GUI thread (runModalJob: the
  // window keeps painting, input waits); while it runs, another save or open returns false.
  bool save(const QString& path);
  bool open(const QString& path);
  void newProject();
  // Offers the newest autosave left by an editor that did not stop cleanly; true if restored.
  bool offerRecovery();

  // The timer's autosave is written on a pool thread (the document is captured on this one),
  // so the window does not stop every few minutes while the user works.
  void setAutosaveInterval(int milliseconds);  // 0 turns autosave off
  // Writes the autosave now, on this thread, if anything changed since the last one; returns
  // the file or "" (scripts and tests).
  QString autosaveNow();
  // A clean close: the autosave is not needed any more.
  void discardAutosaveOnClose();

 signals:
  void statusMessage(const QString& message);

 private:
  // What a project needs read from disk before it replaces the document's content.
  struct Loaded {
    std::vector<LoadedClip> clips;
    std::shared_ptr<const GrammarModel> model;
    std::vector<DocumentVariation> variations;
  };
  // Reads it; touches no Document (it runs on a pool thread). Throws FileError/std::exception,
  // Cancelled.
  static Loaded load(const Project& project, const Progress& progress);
  // Replaces the document's content with `project` (clips loaded, model loaded). Throws
  // FileError/std::exception, Cancelled, leaving the editor as it was.
  void apply(const Project& project, const QString& path, bool modified);
  void error(const QString& title, const QString& message);
  // Asks where a missing sound track went and points the project there (relocated = true);
  // returns a sentence for the status bar ("" when the track is where it was).
  QString locateSoundTrack(Project& project, bool& relocated);
  // The timer's autosave: captured here, written on a pool thread.
  void autosaveInBackground();
  // Every other file operation first lets a running autosave end: one writer at a time, and no
  // autosave lands after the save, open or close that made it stale.
  void waitForAutosave();

  Document* document_;
  QWidget* window_;
  Prompts prompts_;
  QTimer autosave_;
  bool autosaveCurrent_ = true;
  QFuture<void> autosaveJob_;
  // Counts the undo stack's moves and the saves, opens and closes: an autosave finished on the
  // pool thread is current only if neither changed while it was written.
  unsigned long long edits_ = 0;
  unsigned long long sessions_ = 0;
  bool busy_ = false;  // a save, an open or a recovery is running (and waits in the event loop)
};

}  // namespace chaoreo
