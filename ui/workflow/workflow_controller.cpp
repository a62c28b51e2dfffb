#include "ui/workflow/workflow_controller.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <algorithm>
#include <optional>

#include "core/grammar/corpus.h"
#include "core/grammar/model_file.h"
#include "core/io/file_error.h"
#include "core/variation/smoothing_exemplars.h"
#include "core/variation/transition_smoothing.h"
#include "ui/commands/accept_fill_command.h"
#include "ui/commands/generate_variation_command.h"
#include "ui/commands/set_model_command.h"
#include "ui/document/training_clips.h"
#include "ui/workflow/background_task.h"
#include "ui/workflow/shown_variation.h"

namespace chaoreo {

namespace {

// "2 labels not carried to the new states: LeftUpLeg "passe" (nearest state 12°), ...": what
// the status line says when a retraining could not keep every label.
QString lostLabelsSentence(const std::vector<LostLabel>& lost) {
  constexpr std::size_t kNamed = 3;
  QStringList named;
  for (std::size_t i = 0; i < std::min(lost.size(), kNamed); ++i) {
    const LostLabel& l = lost[i];
    const QString why = l.taken ? QObject::tr("its state went to a nearer label")
                        : l.angleDeg > 0
                            ? QObject::tr("nearest state %1°").arg(l.angleDeg, 0, 'f', 0)
                            : QObject::tr("joint not modelled");
    named << QStringLiteral("%1 \u201c%2\u201d (%3)")
                 .arg(QString::fromStdString(l.joint), QString::fromStdString(l.label), why);
  }
  if (lost.size() > kNamed) {
    named << QObject::tr("%n more", nullptr, static_cast<int>(lost.size() - kNamed));
  }
  return QObject::tr("%n label(s) not carried to the new states: %1", nullptr,
                     static_cast<int>(lost.size()))
      .arg(named.join(", "));
}

}  // namespace

WorkflowController::WorkflowController(Document* document, QWidget* window)
    : QObject(window), document_(document), window_(window) {
  createActions();
  connect(document_, &Document::clipAdded, this, [this] { updateActions(); });
  connect(document_, &Document::cleared, this, [this] { updateActions(); });
  connect(document_, &Document::clipChanged, this, [this] { updateActions(); });
  connect(document_, &Document::activeClipChanged, this, [this] { updateActions(); });
  connect(document_, &Document::modelChanged, this, [this] { updateActions(); });
  connect(document_, &Document::activeVariationChanged, this, [this] {
    showActiveVariation(*document_);
    updateActions();
  });
  connect(document_, &Document::variationChanged, this, [this](int index) {
    if (index == document_->activeVariation()) showActiveVariation(*document_);
    updateActions();
  });
  connect(document_, &Document::previewChanged, this, [this] {
    if (!accepting_) showActiveVariation(*document_);
    updateActions();
  });
  connect(document_, &Document::selectionChanged, this, [this] { updateActions(); });
  updateActions();
}

WorkflowController::~WorkflowController() = default;

void WorkflowController::createActions() {
  actions_ = createWorkflowActions(this);
  const WorkflowActions& a = actions_;
  connect(a.trainGrammar, &QAction::triggered, this, [this] { startTraining(); });
  connect(a.loadModel, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        window_, tr("Load Grammar Model"), {}, tr("Chaoreo grammar (*.model);;All files (*)"));
    if (path.isEmpty()) return;
    try {
      loadModelFrom(path);
    } catch (const std::exception& error) {
      report(tr("Could Not Load the Model"), QString::fromStdString(error.what()));
    }
  });
  connect(a.saveModel, &QAction::triggered, this, [this] {
    QString path = QFileDialog::getSaveFileName(window_, tr("Save Grammar Model"), "grammar.model",
                                                tr("Chaoreo grammar (*.model)"));
    if (path.isEmpty()) return;
    try {
      saveModelTo(path);
    } catch (const std::exception& error) {
      report(tr("Could Not Save the Model"), QString::fromStdString(error.what()));
    }
  });
  connect(a.generateVariation, &QAction::triggered, this, [this] { generateVariation(); });
  connect(a.selectJarring, &QAction::triggered, document_, &Document::selectJarring);
  connect(a.smooth, &QAction::triggered, this, [this] { startSmoothing(); });
  connect(a.acceptFills, &QAction::triggered, this, [this] { acceptPreviews(); });
  connect(a.rejectFills, &QAction::triggered, this, [this] { rejectPreviews(); });
}

void WorkflowController::updateActions() {
  const bool busy = task_ && task_->isRunning();
  const bool hasVariation = document_->activeVariation() >= 0;
  actions_.trainGrammar->setEnabled(!busy && !trainingClips(*document_).empty());
  actions_.saveModel->setEnabled(!busy && document_->model() != nullptr);
  actions_.loadModel->setEnabled(!busy);
  actions_.generateVariation->setEnabled(!busy && variationSourceClip() >= 0);
  actions_.selectJarring->setEnabled(!busy && hasVariation);
  actions_.smooth->setEnabled(!busy && hasVariation && document_->model() &&
                              !document_->selectedTransitions().empty());
  actions_.acceptFills->setEnabled(!busy && !document_->previews().empty());
  actions_.rejectFills->setEnabled(!busy && !document_->previews().empty());
}

void WorkflowController::report(const QString& title, const QString& message) {
  emit statusMessage(title + ": " + message);
  // Window-modal and non-blocking, so scripted runs and tests are never stopped by it.
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, window_);
  box->setObjectName("WorkflowErrorDialog");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

// --- training ---------------------------------------------------------------------------

bool WorkflowController::startTraining() {
  TrainingOptions options = document_->trainingOptions();
  // Training again learns the states afresh; the dancer's labels go to the new states nearest
  // the orientations they named (they used to vanish without a word).
  if (const GrammarModel* model = document_->model()) {
    for (auto& [joint, vocabulary] : vocabulariesOf(*model)) {
      if (vocabulary.hasLabels()) options.carriedLabels.emplace(joint, std::move(vocabulary));
    }
  }
  return runTraining(std::move(options), tr("Train grammar"));
}

bool WorkflowController::startRetraining(VocabularySet vocabularies, const QString& what) {
  TrainingOptions options = document_->trainingOptions();
  options.fixedVocabularies = std::move(vocabularies);
  return runTraining(std::move(options), what);
}

bool WorkflowController::runTraining(TrainingOptions options, const QString& commandText) {
  if (task_ && task_->isRunning()) return false;
  QStringList skipped;
  const std::vector<int> clips = trainingClips(*document_, &skipped);
  if (clips.empty()) {
    report(tr("Nothing to Train On"),
           tr("Mark the clips of one dance genre as training corpus in the corpus browser."));
    return false;
  }
  auto corpusClips = std::make_shared<std::vector<Clip>>();
  for (int i : clips) corpusClips->push_back(*document_->clip(i).clip);
  auto result = std::make_shared<std::shared_ptr<GrammarModel>>();
  auto lostLabels = std::make_shared<std::vector<LostLabel>>();
  task_ = std::make_unique<BackgroundTask>(
      window_, tr("Training the grammar on %n clip(s)", nullptr, static_cast<int>(clips.size())),
      [corpusClips, result, lostLabels, options](const Progress& progress) {
        const Corpus corpus(std::move(*corpusClips));
        TrainingJob job{&corpus, options, progress};
        TrainingResult trained = job.run();
        *lostLabels = std::move(trained.lostLabels);
        *result = std::make_shared<GrammarModel>(std::move(trained.model));
      });
  connect(task_.get(), &BackgroundTask::finished, this,
          [this, result, lostLabels, skipped, commandText, count = clips.size()](
              bool cancelled, const QString& error) {
            updateActions();
            if (cancelled) {
              emit statusMessage(tr("Training cancelled; the model is unchanged"));
              emit trainingFinished(false, tr("cancelled"));
              return;
            }
            if (!error.isEmpty() || !*result) {
              report(tr("Training Failed"), error);
              emit trainingFinished(false, error);
              return;
            }
            document_->undoStack()->push(new SetModelCommand(document_, *result, {}, commandText));
            QString message = tr("Trained on %n clip(s)", nullptr, static_cast<int>(count));
            if (!skipped.isEmpty()) {
              message += tr("; left out (other skeleton): %1").arg(skipped.join(", "));
            }
            if (!lostLabels->empty()) message += "; " + lostLabelsSentence(*lostLabels);
            emit statusMessage(message);
            emit trainingFinished(true, message);
          });
  task_->start();
  updateActions();
  return true;
}

void WorkflowController::saveModelTo(const QString& path) {
  if (!document_->model()) throw std::invalid_argument("there is no trained model to save");
  saveGrammarModel(path.toStdString(), *document_->model());
  document_->setModelPath(QFileInfo(path).absoluteFilePath());
}

void WorkflowController::loadModelFrom(const QString& path) {
  auto model = std::make_shared<GrammarModel>(loadGrammarModel(path.toStdString()));
  document_->undoStack()->push(
      new SetModelCommand(document_, std::move(model), QFileInfo(path).absoluteFilePath(),
                          tr("Load grammar %1").arg(QFileInfo(path).fileName())));
}

// --- variations -------------------------------------------------------------------------

int WorkflowController::variationSourceClip() const {
  const int active = document_->activeClipIndex();
  if (active >= 0 && !document_->isDerived(active)) return active;
  const int variation = document_->activeVariation();
  return variation >= 0 ? document_->variation(variation).variation.sourceClip : -1;
}

bool WorkflowController::generateVariation() {
  if (task_ && task_->isRunning()) return false;
  const int source = variationSourceClip();
  if (source < 0) return false;
  // Generating again used to rebuild over a variation and its accepted fills without a word.
  int replacing = -1;
  const int active = document_->activeVariation();
  if (active >= 0 && !document_->variation(active).variation.fills.empty()) {
    QMessageBox box(QMessageBox::Question, tr("Generate Variation"),
                    tr("%1 has %n accepted fill(s).", nullptr,
                       static_cast<int>(document_->variation(active).variation.fills.size()))
                        .arg(QString::fromStdString(document_->variation(active).variation.name)),
                    QMessageBox::Cancel, window_);
    box.setInformativeText(tr("Replace it and its fills, or keep it and make a new variation?"));
    QPushButton* replace = box.addButton(tr("Replace"), QMessageBox::DestructiveRole);
    QPushButton* keep = box.addButton(tr("Keep as New Variation"), QMessageBox::AcceptRole);
    box.setDefaultButton(keep);
    box.exec();
    if (box.clickedButton() == replace) {
      replacing = active;
    } else if (box.clickedButton() != keep) {
      return false;
    }
  }
  const std::shared_ptr<const Clip> clip = document_->clip(source).clip;
  const VariationParameters parameters = document_->variationParameters();
  const std::string name = replacing >= 0 ? document_->variation(replacing).variation.name
                                          : document_->nextVariationName(clip->name);
  auto result = std::make_shared<std::optional<GeneratedVariation>>();
  task_ = std::make_unique<BackgroundTask>(
      window_, tr("Generating %1").arg(QString::fromStdString(name)),
      [clip, source, parameters, name, result](const Progress& progress) {
        progress.check();
        *result = chaoreo::generateVariation(*clip, source, parameters, name);
      });
  connect(task_.get(), &BackgroundTask::finished, this,
          [this, result, replacing](bool cancelled, const QString& error) {
            updateActions();
            if (cancelled) {
              emit statusMessage(tr("Generate cancelled"));
              return;
            }
            if (!error.isEmpty() || !*result) {
              report(tr("Could Not Make the Variation"), error);
              return;
            }
            document_->undoStack()->push(
                new GenerateVariationCommand(document_, std::move(**result), replacing));
          });
  task_->start();
  updateActions();
  return true;
}

// --- smoothing --------------------------------------------------------------------------

bool WorkflowController::startSmoothing() {
  if (task_ && task_->isRunning()) return false;
  const int active = document_->activeVariation();
  if (active < 0 || !document_->model()) {
    report(tr("Cannot Smooth"), tr("Train or load a grammar and generate a variation first."));
    return false;
  }
  const ProjectVariation& variation = document_->variation(active).variation;
  std::vector<int> transitions;
  int alreadySmoothed = 0;  // selected inside an accepted fill: said in the status, not dropped
  for (int t : document_->selectedTransitions()) {
    if (!overlapsFill(variation, t, t + 1)) {
      transitions.push_back(t);
    } else {
      ++alreadySmoothed;
    }
  }
  if (transitions.empty()) {
    report(tr("Nothing to Smooth"), tr("Select transitions that are not smoothed yet."));
    return false;
  }
  // The variation's other cuts: no fill's seam reads its velocity across one.
  std::vector<int> otherCuts;
  for (const ProjectTransition& t : variation.transitions) otherCuts.push_back(t.index);
  document_->setPreviews({});
  struct Outcome {
    std::vector<ProjectFill> fills;
    std::vector<SmoothingFailure> failures;
    int covered = 0;  // transitions inside another fill's window: smoothed by it
  };
  // The same core path as chaoreo-cli smooth, with the fill length and mode of the smoothing
  // controls (the project's SmoothingChoice; by default keep the length, the natural fill
  // length but at least 1/3 s). Counts become seconds at the music's tempo.
  SmoothingOptions options;
  const SmoothingChoice& choice = document_->smoothingChoice();
  const SoundTrack* sound = document_->soundTrack();
  const std::optional<FillLength> length = choice.fillLength(sound ? sound->saved.tempoBpm : 0.0);
  if (!length) {
    report(tr("Cannot Smooth"),
           tr("A fill length in counts needs the music's tempo: add a sound track with a "
              "tempo, or choose the length in frames or seconds."));
    return false;
  }
  options.mode = choice.mode;
  options.length = *length;
  options.carryFloor = variation.parameters.placement == "travel";
  const std::shared_ptr<const Clip> source = document_->sourceClip(variation.sourceClip);
  if (source) options.rootStepLimit = largestRootStep(source->motion);
  auto outcome = std::make_shared<Outcome>();
  std::shared_ptr<const GrammarModel> model = document_->sharedModel();
  // smoothTransitions reads the variation at the unfilled order's frames: accepted inserts
  // are left out of it (they would move every later frame) and their floor shift is added to
  // the new fills after them below, as spliceFills adds it to the frames around them.
  std::shared_ptr<const Clip> played = document_->playedVariation(active);
  const bool hasInserts = std::any_of(variation.fills.begin(), variation.fills.end(),
                                      [](const ProjectFill& f) { return f.inserts(); });
  if (hasInserts && source) {
    ProjectVariation keepLengthOnly = variation;
    std::erase_if(keepLengthOnly.fills, [](const ProjectFill& f) { return f.inserts(); });
    played = std::make_shared<const Clip>(playVariation(*source, keepLengthOnly));
  }
  // The exemplar fill reads the clips the grammar was trained on, as chaoreo-cli smooth does
  // (smoothing_exemplars.h): the open capture clips, and those of its source files that are
  // not open read from disk, so that the fill does not depend on which takes are open.
  std::vector<std::shared_ptr<const Clip>> capture;
  for (int c = 0; c < document_->clipCount(); ++c) {
    if (!document_->isDerived(c) && document_->clip(c).clip)
      capture.push_back(document_->clip(c).clip);
  }
  task_ = std::make_unique<BackgroundTask>(
      window_, tr("Smoothing %n transition(s)", nullptr, static_cast<int>(transitions.size())),
      [model, played, transitions, options, source, capture, accepted = variation.fills, otherCuts,
       outcome](const Progress& progress) mutable {
        if (source) {
          std::vector<const Clip*> candidates;
          for (const auto& clip : capture) candidates.push_back(clip.get());
          const std::vector<Clip> notOpen = loadMissingTrainingClips(*model, candidates);
          for (const Clip& clip : notOpen) candidates.push_back(&clip);
          progress.check();
          options.exemplars =
              makeExemplarLibrary(*model, chooseExemplarCorpus(*model, candidates, *source));
        }
        for (SmoothedTransition& s : smoothTransitions(*model, *played, transitions, options, {},
                                                       progress, accepted, otherCuts)) {
          if (s.result) {
            ProjectFill& fill = s.result->fill;
            Eigen::Vector3d shift = Eigen::Vector3d::Zero();
            for (const ProjectFill& a : accepted)
              if (a.inserts() && a.begin <= fill.begin) shift += a.shift;
            if (!shift.isZero()) {
              for (auto& frame : fill.translations)
                if (!frame.empty()) frame[0] += shift;
            }
            outcome->fills.push_back(std::move(fill));
          } else if (s.coveredBy >= 0) {
            ++outcome->covered;  // not a failure: that fill replaced its frames
          } else {
            outcome->failures.push_back(
                {s.transitionIndex, QString::fromStdString(s.problem)});
          }
        }
      });
  connect(task_.get(), &BackgroundTask::finished, this,
          [this, outcome, active, alreadySmoothed](bool cancelled, const QString& error) {
            updateActions();
            const int failures = static_cast<int>(outcome->failures.size());
            document_->setSmoothingFailures(std::move(outcome->failures));
            if (cancelled || !error.isEmpty() || document_->activeVariation() != active) {
              emit statusMessage(cancelled ? tr("Smoothing cancelled") : error);
              emit smoothingFinished(0, failures);
              return;
            }
            const int found = static_cast<int>(outcome->fills.size());
            document_->setPreviews(std::move(outcome->fills));
            QString message = tr("%n fill(s) to preview: Accept or Reject", nullptr, found);
            if (outcome->covered > 0) {
              message += tr(" (%n more transition(s) inside them)", nullptr, outcome->covered);
            }
            if (alreadySmoothed > 0) {
              message += tr("; %n selected transition(s) already inside accepted fills", nullptr,
                            alreadySmoothed);
            }
            // The count only: a list of reasons ran past the window's edge (issue 18 item 10).
            // Each reason is on its transition's tooltip.
            if (failures > 0) {
              message += tr("; %n not smoothed (point at its mark on the Variation track for why)",
                            nullptr, failures);
            }
            emit statusMessage(message);
            emit smoothingFinished(found, failures);
          });
  task_->start();
  updateActions();
  return true;
}

int WorkflowController::acceptPreviews() {
  const int active = document_->activeVariation();
  if (active < 0) return 0;
  // The previews that fit (none overlaps an accepted fill or one taken before it), as one
  // edit: one command, one replay of the variation.
  ProjectVariation taken = document_->variation(active).variation;
  std::vector<ProjectFill> fills;
  for (const ProjectFill& fill : document_->previews()) {
    if (overlapsFill(taken, fill.begin, fill.end)) continue;
    insertFill(taken, fill);
    fills.push_back(fill);
  }
  const int accepted = static_cast<int>(fills.size());
  const int leftOut = static_cast<int>(document_->previews().size()) - accepted;
  accepting_ = accepted > 0;  // the command's variationChanged shows the variation
  document_->setPreviews({});
  accepting_ = false;
  if (accepted > 0)
    document_->undoStack()->push(new AcceptFillCommand(document_, active, std::move(fills)));
  document_->setSelectedTransitions({});
  // A preview left out is said, never dropped in silence (issue 18 item 10: "43 of 44").
  QString message = tr("Accepted %n smoothing(s)", nullptr, accepted);
  if (leftOut > 0) {
    message += tr("; %n left out: it overlaps an accepted fill", nullptr, leftOut);
  }
  emit statusMessage(message);
  return accepted;
}

void WorkflowController::rejectPreviews() {
  document_->setPreviews({});
  emit statusMessage(tr("Smoothing rejected"));
}

void WorkflowController::waitForTask() {
  if (task_) task_->waitUntilDone();
}

void WorkflowController::showSourcePosture(int sourceFrame) {
  const int best = nearestOutputFrame(*document_, sourceFrame);
  if (best < 0) return;
  const int shownClip = document_->shownVariationClip();
  if (document_->activeClipIndex() != shownClip) document_->setActiveClip(shownClip);
  document_->setCurrentFrame(best);
  emit statusMessage(tr("Source posture %1, played at frame %2").arg(sourceFrame).arg(best));
}

}  // namespace chaoreo
