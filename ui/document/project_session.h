#pragma once
// The editor's project: the whole session (clips, training corpus marks, grammar model,
// variations and their fills, view state) saved to and opened from a project file
// (core/project/project_file.h, atomic), autosaved every few minutes, and recovered after a
// crash. The title's modified mark is the undo stack's clean state.
//
// Questions to the user (where is this clip? recover this autosave?) and error messages go
// through `Prompts`, dialogs by default, so tests and scripts can answer them.

#include <QObject>
#include <QString>
#include <QTimer>
#include <filesystem>
#include <functional>

#include "core/project/autosave.h"
#include "core/project/clip_relocation.h"
#include "core/project/project.h"

class QWidget;

namespace chaoreo {

class EditorDocument;
class WorkflowController;

class ProjectSession : public QObject {
  Q_OBJECT

 public:
  struct Prompts {
    // Where the missing clip is now; "" gives up opening the project.
    std::function<QString(const MissingClip& missing)> locateClip;
    // Whether to restore this autosave.
    std::function<bool(const RecoveryCandidate& candidate)> offerRecovery;
    std::function<void(const QString& title, const QString& message)> showError;
  };

  ProjectSession(EditorDocument* document, WorkflowController* workflow, QWidget* window);

  Prompts& prompts() { return prompts_; }
  // The project file ("" while untitled) and the name the title shows.
  QString path() const { return path_; }
  QString displayName() const;
  bool isModified() const;

  // The session as a project (paths absolute; the model path "" if not saved anywhere yet).
  Project capture() const;

  // Each returns false after telling the user why (through Prompts::showError); a failed
  // open changes nothing.
  bool save(const QString& path);
  bool open(const QString& path);
  void newProject();
  // Offers the newest autosave left by an editor that did not stop cleanly; true if restored.
  bool offerRecovery();

  void setAutosaveInterval(int milliseconds);  // 0 turns autosave off
  // Writes the autosave now if anything changed since the last one; returns the file or "".
  QString autosaveNow();
  // A clean close: the autosave is not needed any more.
  void discardAutosaveOnClose();

 signals:
  void titleChanged();
  void statusMessage(const QString& message);

 private:
  // Replaces the editor's session with `project` (clips loaded, model loaded). Throws
  // FileError/std::exception, leaving the editor as it was.
  void apply(const Project& project, const QString& path, bool modified);
  void error(const QString& title, const QString& message);

  EditorDocument* document_;
  WorkflowController* workflow_;
  QWidget* window_;
  Prompts prompts_;
  QString path_;
  QTimer autosave_;
  bool autosaveCurrent_ = true;
};

}  // namespace chaoreo
