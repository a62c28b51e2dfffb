#include "ui/document/project_session.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMessageBox>
#include <QWidget>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <map>

#include "core/audio/audio_decoder.h"
#include "core/grammar/model_file.h"
#include "core/io/clip_loader.h"
#include "core/io/file_error.h"
#include "core/project/project_file.h"
#include "core/project/sound_track_relocation.h"
#include "core/variation/smoothing_choice.h"
#include "ui/document/document.h"
#include "ui/document/modal_job.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
constexpr int kDefaultAutosaveMs = 3 * 60 * 1000;

// Marks the session busy for a scope: a save or an open waiting for its file work runs the
// event loop, and nothing in there may start another one.
class BusyScope {
 public:
  explicit BusyScope(bool& busy) : busy_(busy) { busy_ = true; }
  ~BusyScope() { busy_ = false; }
  BusyScope(const BusyScope&) = delete;
  BusyScope& operator=(const BusyScope&) = delete;

 private:
  bool& busy_;
};

QString text(const std::exception& e) {
  return QString::fromStdString(e.what());
}

// Writes `project` as the autosave of the project file `projectPath` ("" while untitled), with
// `ownModel` (a model not saved anywhere yet, or null) beside it so that recovery finds it.
// Returns the autosave written; throws what the writes throw. Touches no Document.
fs::path writeAutosaveWithModel(Project project, const std::string& projectPath,
                                const std::shared_ptr<const GrammarModel>& ownModel) {
  const fs::path target =
      projectPath.empty() ? untitledAutosavePath() : autosavePathBeside(projectPath);
  if (ownModel) {
    fs::create_directories(target.parent_path());
    fs::path modelFile = target;
    modelFile += ".model";
    saveGrammarModel(modelFile, *ownModel);
    project.model = {modelFile, true};
  }
  return writeAutosave(project, projectPath);
}

}  // namespace

ProjectSession::ProjectSession(Document* document, QWidget* window)
    : QObject(window), document_(document), window_(window) {
  prompts_.locateClip = [this](const MissingClip& missing) {
    const QString name = QString::fromStdString(missing.path.filename().string());
    QMessageBox::information(window_, tr("Clip Moved"),
                             tr("The project's clip %1 is not at\n%2\nShow where it is now.")
                                 .arg(name, QString::fromStdString(missing.path.string())));
    return QFileDialog::getOpenFileName(
        window_, tr("Where is %1?").arg(name), {},
        tr("Motion (*.bvh *.gltf *.glb *.fbx *.dae);;All files (*)"));
  };
  prompts_.locateSoundTrack = [this](const fs::path& missing) {
    const QString name = QString::fromStdString(missing.filename().string());
    const auto answer = QMessageBox::question(
        window_, tr("Sound Track Missing"),
        tr("The project's sound track %1 is not at\n%2\nShow where it is now? Without it the "
           "project opens silent; its beats and counts are kept.")
            .arg(name, QString::fromStdString(missing.string())),
        QMessageBox::Open | QMessageBox::Ignore, QMessageBox::Open);
    if (answer != QMessageBox::Open) return QString();
    return QFileDialog::getOpenFileName(
        window_, tr("Where is %1?").arg(name), {},
        tr("Sound (*.wav *.flac *.ogg *.oga *.opus *.mp3 *.aif *.aiff);;All files (*)"));
  };
  prompts_.offerRecovery = [this](const RecoveryCandidate& candidate) {
    const QString project = candidate.projectPath.empty()
                                ? tr("an untitled session")
                                : QString::fromStdString(candidate.projectPath.string());
    return QMessageBox::question(
               window_, tr("Recover Unsaved Work?"),
               tr("Chaoreo stopped before saving %1 (%2).\nRestore the autosaved work?")
                   .arg(project, QString::fromStdString(candidate.reason)),
               QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
  };
  prompts_.showError = [this](const QString& title, const QString& message) {
    QMessageBox::warning(window_, title, message);
  };
  connect(document_->undoStack(), &QUndoStack::indexChanged, this, [this] {
    autosaveCurrent_ = false;
    ++edits_;
  });
  connect(&autosave_, &QTimer::timeout, this, [this] { autosaveInBackground(); });
  autosave_.start(kDefaultAutosaveMs);
}

ProjectSession::~ProjectSession() {
  waitForAutosave();
}

void ProjectSession::waitForAutosave() {
  autosaveJob_.waitForFinished();
}

void ProjectSession::error(const QString& title, const QString& message) {
  emit statusMessage(title + ": " + message);
  if (prompts_.showError) prompts_.showError(title, message);
}

Project ProjectSession::capture() const {
  Project project;
  std::map<int, int> projectIndex;  // document clip -> project clip (derived clips left out)
  for (int i = 0; i < document_->clipCount(); ++i) {
    if (document_->isDerived(i)) continue;
    const Clip& clip = *document_->clip(i).clip;
    projectIndex[i] = static_cast<int>(project.clips.size());
    ProjectClip saved;
    saved.name = clip.name;
    saved.path = fs::absolute(clip.sourcePath);
    saved.inCorpus = document_->isTraining(i);
    saved.frameCount = clip.motion.frameCount();
    saved.jointCount = clip.skeleton.jointCount();
    saved.captureFps = document_->captureRateOverride(i);
    saved.dancer = document_->dancer(i);
    // Clamped so that a marker somehow left past a shortened clip cannot refuse the whole save.
    const int last = std::max(saved.frameCount - 1, 0);
    for (const TimelineMarker& m : document_->clipMarkers(i))
      saved.markers.push_back({std::clamp(m.frame, 0, last), m.label.toStdString()});
    // The whole clip is what a clip plays without in/out points: stored as none.
    const PlayRange range = document_->clipPlayRange(i);
    if (range != PlayRange{0, last}) saved.playRange = ProjectPlayRange{range.in, range.out};
    project.clips.push_back(std::move(saved));
  }
  project.model.path = document_->modelPath().toStdString();
  const TrainingOptions& training = document_->trainingOptions();
  project.training.errorBoundDeg = training.vocabulary.errorBoundDeg;
  project.training.maxStates = training.vocabulary.maxStates;
  project.training.seed = static_cast<unsigned>(training.vocabulary.seed);
  project.training.maskedJoints = training.maskedJoints;
  if (const SoundTrack* sound = document_->soundTrack()) project.soundTrack = sound->saved;
  project.variations = document_->projectVariations();
  for (ProjectVariation& v : project.variations) v.sourceClip = projectIndex.at(v.sourceClip);
  ViewState& view = project.view;
  int active = document_->activeClipIndex();
  if (active >= 0 && document_->isDerived(active)) active = document_->compareClipIndex();
  view.activeClip = projectIndex.contains(active) ? projectIndex[active] : -1;
  view.activeVariation = document_->activeVariation();
  view.currentFrame = document_->currentFrame();
  view.selectedTransitions = document_->selectedTransitions();
  view.editor["showingVariation"] =
      document_->activeClipIndex() >= 0 && document_->isDerived(document_->activeClipIndex());
  view.editor["smoothing"] = smoothingChoiceToJson(document_->smoothingChoice());
  if (editorView_.capture) view.editor.update(editorView_.capture());
  return project;
}

bool ProjectSession::save(const QString& path) {
  if (path.isEmpty() || busy_) return false;
  const BusyScope busy(busy_);
  waitForAutosave();
  ++sessions_;
  try {
    Project project = capture();
    const fs::path file = fs::absolute(path.toStdString());
    // A model trained here and never saved is the project's own: it goes beside the file,
    // written with the project as one set (both old files stay whole if either write fails).
    std::shared_ptr<const GrammarModel> ownModel;
    if (document_->model() && project.model.path.empty()) {
      fs::path modelFile = file;
      modelFile.replace_extension(".model");
      ownModel = document_->sharedModel();  // immutable: safe to read on the pool thread
      project.model = {modelFile, true};
    }
    const int savedIndex = document_->undoStack()->index();
    // Formatting and writing off the GUI thread (a quarter of a second for two takes and their
    // grammar); the document is read above and changed below, on this thread only.
    runModalJob(window_, {tr("Saving %1").arg(QFileInfo(path).fileName())},
                [&project, &file, &ownModel](const Progress&) {
                  const std::string modelText = ownModel ? formatGrammarModel(*ownModel) : "";
                  saveProjectWithModel(file, project, modelText);
                });
    if (ownModel) document_->setModelPath(QString::fromStdString(project.model.path.string()));
    if (document_->fileName().isEmpty())
      discardAutosave({});  // the untitled autosave is now a real project
    document_->setFileName(QString::fromStdString(file.string()));
    discardAutosave(file);
    // An edit that arrived while the file was written (a training that finished) is not in it:
    // the document stays modified then.
    if (document_->undoStack()->index() == savedIndex) {
      document_->undoStack()->setClean();
      autosaveCurrent_ = true;
    }
    emit statusMessage(tr("Saved %1").arg(document_->fileName()));
    return true;
  } catch (const std::exception& e) {
    error(tr("Could Not Save the Project"), text(e));
    return false;
  }
}

ProjectSession::Loaded ProjectSession::load(const Project& project, const Progress& progress) {
  // Everything is read before anything is replaced, so a failure changes nothing.
  Loaded out;
  const double steps = static_cast<double>(project.clips.size()) + 2.0;
  for (std::size_t i = 0; i < project.clips.size(); ++i) {
    const ProjectClip& clip = project.clips[i];
    progress.check();
    progress.report(static_cast<double>(i) / steps,
                    tr("Reading %1").arg(QString::fromStdString(clip.name)).toStdString());
    Clip loaded = loadClip(clip.path);  // BVH, or glTF/FBX/DAE through Assimp
    if (auto mismatch = relocatedClipMismatch(clip, loaded)) {
      throw FileError(clip.path.string(), 0, *mismatch);
    }
    out.clips.push_back(makeLoadedClip(std::move(loaded)));
  }
  progress.check();
  if (!project.model.path.empty()) {
    progress.report((steps - 2.0) / steps, tr("Reading the grammar").toStdString());
    out.model = std::make_shared<const GrammarModel>(loadGrammarModel(project.model.path));
  }
  progress.check();
  progress.report((steps - 1.0) / steps, tr("Replaying the variations").toStdString());
  out.variations = replayVariations(project.variations, out.clips);
  progress.check();
  return out;
}

void ProjectSession::apply(const Project& project, const QString& path, bool modified) {
  // Reading the clips, the grammar and the variations runs off the GUI thread (half a second
  // for two takes), with Cancel; replacing the document's content stays on it.
  Loaded loaded;
  runModalJob(window_, {tr("Opening %1").arg(QFileInfo(path).fileName()), /*cancellable=*/true},
              [&loaded, &project](const Progress& progress) { loaded = load(project, progress); });
  std::vector<LoadedClip>& clips = loaded.clips;
  std::shared_ptr<const GrammarModel>& model = loaded.model;
  std::vector<DocumentVariation>& variations = loaded.variations;

  document_->clear();
  for (std::size_t i = 0; i < clips.size(); ++i) {
    const int index = document_->addClip(std::move(clips[i]));
    const ProjectClip& saved = project.clips[i];
    document_->setTraining(index, saved.inCorpus);
    std::vector<TimelineMarker> markers;
    for (const ProjectMarker& m : saved.markers)
      markers.push_back({m.frame, QString::fromStdString(m.name)});
    const PlayRange whole{0, std::max(saved.frameCount - 1, 0)};
    const PlayRange range =
        saved.playRange ? PlayRange{saved.playRange->in, saved.playRange->out} : whole;
    document_->restoreClipTimeline(index, range, std::move(markers));
  }
  if (project.soundTrack) document_->setSoundTrack(SoundTrack{*project.soundTrack, nullptr});
  document_->setModel(model);
  document_->setModelPath(QString::fromStdString(project.model.path.string()));
  TrainingOptions training = document_->trainingOptions();
  training.vocabulary.errorBoundDeg = project.training.errorBoundDeg;
  training.vocabulary.maxStates = project.training.maxStates;
  training.vocabulary.seed = project.training.seed;
  training.maskedJoints = project.training.maskedJoints;
  document_->setTrainingOptions(training);
  // The smoothing controls (absent from projects made before them: the defaults). A choice
  // that cannot be read is said and replaced by the defaults; the rest of the project opens.
  SmoothingChoice smoothing;
  if (auto saved = project.view.editor.find("smoothing"); saved != project.view.editor.end()) {
    try {
      smoothing = smoothingChoiceFromJson(*saved, "view.editor.smoothing");
    } catch (const std::invalid_argument& e) {
      error(tr("Smoothing Settings Not Read"),
            tr("%1: %2; smoothing with the natural length, keeping the dance's length.")
                .arg(QFileInfo(path).fileName(), QString::fromUtf8(e.what())));
    }
  }
  document_->setSmoothingChoice(smoothing);
  const ViewState& view = project.view;
  if (view.activeClip >= 0) document_->setActiveClip(view.activeClip);
  document_->restoreVariations(std::move(variations), view.activeVariation,
                               view.selectedTransitions);
  // After the variations, so that those made from a retimed clip are replayed at its rate.
  for (std::size_t i = 0; i < project.clips.size(); ++i) {
    if (project.clips[i].captureFps > 0.0)
      document_->setCaptureRate(static_cast<int>(i), project.clips[i].captureFps);
    document_->setDancer(static_cast<int>(i), project.clips[i].dancer);
  }
  const bool showVariation = view.editor.value("showingVariation", false);
  if (!showVariation && view.activeClip >= 0) document_->setActiveClip(view.activeClip);
  document_->setCurrentFrame(view.currentFrame);
  if (editorView_.restore) editorView_.restore(view.editor);
  document_->undoStack()->clear();
  document_->setFileName(path);
  if (modified) {
    document_->undoStack()->resetClean();
  } else {
    document_->undoStack()->setClean();
  }
  autosaveCurrent_ = !modified;
}

bool ProjectSession::open(const QString& path) {
  if (busy_) return false;
  const BusyScope busy(busy_);
  waitForAutosave();
  ++sessions_;
  try {
    Project project;
    runModalJob(window_, {tr("Opening %1").arg(QFileInfo(path).fileName()), true},
                [&project, file = fs::path(path.toStdString())](const Progress&) {
                  project = loadProject(file);  // reading and parsing a few megabytes of JSON
                });
    const QString absolute = QString::fromStdString(fs::absolute(path.toStdString()).string());
    // Clips that moved: ask where they are; a relocated folder finds its neighbours too.
    bool relocated = false;
    for (auto missing = missingClips(project); !missing.empty(); missing = missingClips(project)) {
      const QString where = prompts_.locateClip ? prompts_.locateClip(missing.front()) : QString();
      if (where.isEmpty()) {
        error(tr("Project Not Opened"),
              tr("%1 needs %2, which is missing.")
                  .arg(path, QString::fromStdString(missing.front().path.string())));
        return false;
      }
      relocateClip(project, missing.front().clip, where.toStdString());
      relocated = true;
    }
    const QString soundNote = locateSoundTrack(project, relocated);
    bool modified = relocated;  // the new clip paths are not saved yet
    if (auto recovery = findRecovery(absolute.toStdString())) {
      if (prompts_.offerRecovery && prompts_.offerRecovery(*recovery)) {
        project = recovery->project;
        modified = true;
      }
    }
    apply(project, absolute, modified);
    emit statusMessage(soundNote.isEmpty() ? tr("Opened %1").arg(absolute)
                                           : tr("Opened %1. %2").arg(absolute, soundNote));
    return true;
  } catch (const Cancelled&) {
    emit statusMessage(tr("Opening %1 cancelled; nothing changed").arg(path));
    return false;
  } catch (const std::exception& e) {
    error(tr("Could Not Open the Project"), text(e));
    return false;
  }
}

QString ProjectSession::locateSoundTrack(Project& project, bool& relocated) {
  const auto missing = missingSoundTrack(project);
  if (!missing) return {};
  const QString file = QString::fromStdString(missing->string());
  const QString where = prompts_.locateSoundTrack ? prompts_.locateSoundTrack(*missing) : QString();
  if (where.isEmpty()) {
    return tr("Its sound track %1 is missing; the counts are kept (double-click the "
              "timeline's waveform row to find the file).")
        .arg(file);
  }
  try {
    const double seconds = probeAudioFile(where.toStdString()).durationSeconds();
    const ProjectSoundTrack expected = *project.soundTrack;
    relocateSoundTrack(project, where.toStdString());
    relocated = true;
    if (auto mismatch = relocatedSoundTrackMismatch(expected, seconds)) {
      return tr("Sound track now %1, but %2.").arg(where, QString::fromStdString(*mismatch));
    }
    return tr("Sound track now %1.").arg(where);
  } catch (const std::exception& e) {
    return tr("Its sound track %1 is missing (%2).").arg(file, text(e));
  }
}

void ProjectSession::newProject() {
  waitForAutosave();
  ++sessions_;
  discardAutosave(document_->fileName().toStdString());
  document_->clear();
  document_->setFileName({});
  document_->undoStack()->setClean();
  autosaveCurrent_ = true;
}

bool ProjectSession::offerRecovery() {
  if (busy_) return false;
  const BusyScope busy(busy_);
  waitForAutosave();
  ++sessions_;
  for (const RecoveryCandidate& candidate : findOrphanedAutosaves()) {
    if (!prompts_.offerRecovery || !prompts_.offerRecovery(candidate)) continue;
    try {
      apply(candidate.project, QString::fromStdString(candidate.projectPath.string()), true);
      std::error_code ignored;
      fs::remove(candidate.autosavePath, ignored);  // this session autosaves under its own name
      emit statusMessage(tr("Recovered the autosaved work"));
      return true;
    } catch (const Cancelled&) {
      emit statusMessage(tr("Recovery cancelled; the autosave is kept"));
      return false;
    } catch (const std::exception& e) {
      error(tr("Could Not Recover"), text(e));
    }
  }
  return false;
}

void ProjectSession::setAutosaveInterval(int milliseconds) {
  if (milliseconds <= 0) {
    autosave_.stop();
  } else {
    autosave_.start(milliseconds);
  }
}

QString ProjectSession::autosaveNow() {
  // Not while a save or an open waits for its file work (the autosave timer fires in there).
  waitForAutosave();
  if (busy_ || autosaveCurrent_ || document_->clipCount() == 0) return {};
  try {
    Project project = capture();
    const std::shared_ptr<const GrammarModel> ownModel =
        project.model.path.empty() ? document_->sharedModel() : nullptr;
    const fs::path written =
        writeAutosaveWithModel(std::move(project), document_->fileName().toStdString(), ownModel);
    autosaveCurrent_ = true;
    emit statusMessage(tr("Autosaved"));
    return QString::fromStdString(written.string());
  } catch (const std::exception& e) {
    emit statusMessage(tr("Autosave failed: %1").arg(text(e)));
    return {};
  }
}

void ProjectSession::autosaveInBackground() {
  if (busy_ || autosaveCurrent_ || document_->clipCount() == 0 || autosaveJob_.isRunning()) return;
  Project project;
  try {
    project = capture();
  } catch (const std::exception& e) {
    emit statusMessage(tr("Autosave failed: %1").arg(text(e)));
    return;
  }
  // The model is immutable and shared: the pool thread reads it while the document moves on.
  std::shared_ptr<const GrammarModel> ownModel =
      project.model.path.empty() ? document_->sharedModel() : nullptr;
  auto failure = std::make_shared<QString>();
  auto* watcher = new QFutureWatcher<void>(this);
  connect(watcher, &QFutureWatcher<void>::finished, this,
          [this, watcher, failure, edits = edits_, sessions = sessions_] {
            watcher->deleteLater();
            if (sessions != sessions_) return;  // a save, open or close came after it
            if (!failure->isEmpty()) {
              emit statusMessage(tr("Autosave failed: %1").arg(*failure));
              return;
            }
            if (edits == edits_) autosaveCurrent_ = true;  // no edit since it was captured
            emit statusMessage(tr("Autosaved"));
          });
  autosaveJob_ = QtConcurrent::run([project = std::move(project),
                                    path = document_->fileName().toStdString(), ownModel, failure] {
    try {
      writeAutosaveWithModel(project, path, ownModel);
    } catch (const std::exception& e) {
      *failure = text(e);
    }
  });
  watcher->setFuture(autosaveJob_);
}

void ProjectSession::discardAutosaveOnClose() {
  waitForAutosave();
  ++sessions_;
  discardAutosave(document_->fileName().toStdString());
}

}  // namespace chaoreo
