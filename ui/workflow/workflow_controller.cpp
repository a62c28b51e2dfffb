#include "ui/workflow/workflow_controller.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <algorithm>
#include <cmath>

#include "core/grammar/corpus.h"
#include "core/grammar/model_file.h"
#include "core/io/file_error.h"
#include "core/project/smoothing_exemplars.h"
#include "core/project/transition_smoothing.h"
#include "ui/app/app_icon.h"
#include "ui/commands/accept_fill_command.h"
#include "ui/commands/generate_variation_command.h"
#include "ui/commands/set_model_command.h"
#include "ui/workflow/background_task.h"

namespace chaoreo {
namespace {

bool sameSkeleton(const Skeleton& a, const Skeleton& b) {
  if (a.jointCount() != b.jointCount()) return false;
  for (int j = 0; j < a.jointCount(); ++j) {
    const auto& ja = a.joints[static_cast<std::size_t>(j)];
    const auto& jb = b.joints[static_cast<std::size_t>(j)];
    if (ja.name != jb.name || ja.parent != jb.parent) return false;
  }
  return true;
}

QAction* makeAction(QObject* parent, const QString& text, const QString& icon, const QString& tip,
                    const QKeySequence& shortcut = {}) {
  auto* action = new QAction(icon.isEmpty() ? QIcon() : editorIcon(icon), text, parent);
  if (!shortcut.isEmpty()) action->setShortcut(shortcut);
  action->setToolTip(tip);
  action->setStatusTip(tip);
  return action;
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
    showVariation();
    updateActions();
  });
  connect(document_, &Document::variationChanged, this, [this](int index) {
    if (index == document_->activeVariation()) showVariation();
    updateActions();
  });
  connect(document_, &Document::previewChanged, this, [this] {
    showVariation();
    updateActions();
  });
  connect(document_, &Document::selectionChanged, this, [this] { updateActions(); });
  updateActions();
}

WorkflowController::~WorkflowController() = default;

void WorkflowController::createActions() {
  WorkflowActions& a = actions_;
  a.trainGrammar = makeAction(this, tr("&Train Grammar…"), "",
                              tr("Learn the grammar from the clips marked as training corpus"),
                              Qt::CTRL | Qt::Key_T);
  a.loadModel = makeAction(this, tr("&Load Grammar Model…"), "", tr("Open a trained model file"));
  a.saveModel = makeAction(this, tr("Sa&ve Grammar Model…"), "", tr("Save the trained model"));
  a.generateVariation =
      makeAction(this, tr("&Generate Variation"), "",
                 tr("Make a chaotic variation of the shown clip"), Qt::CTRL | Qt::Key_G);
  a.selectJarring =
      makeAction(this, tr("Select &Jarring Transitions"), "",
                 tr("Select every jarring transition not yet smoothed"), Qt::CTRL | Qt::Key_J);
  a.smooth = makeAction(this, tr("&Smooth Selected"), "",
                        tr("Search the grammar for in-between motion at the selected transitions"),
                        Qt::CTRL | Qt::Key_M);
  a.acceptFills = makeAction(this, tr("&Accept Smoothing"), "", tr("Keep the previewed fills"),
                             Qt::CTRL | Qt::Key_Return);
  a.rejectFills = makeAction(this, tr("&Reject Smoothing"), "",
                             tr("Throw the previewed fills away"), Qt::CTRL | Qt::Key_Backspace);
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
  actions_.trainGrammar->setEnabled(!busy && !trainingClips().empty());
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

std::vector<int> WorkflowController::trainingClips(QStringList* skipped) const {
  std::vector<int> marked;
  for (int i = 0; i < document_->clipCount(); ++i) {
    if (document_->isTraining(i) && !document_->isDerived(i)) marked.push_back(i);
  }
  if (marked.empty()) return {};
  // A corpus shares one skeleton: the one most marked clips have (the active clip's on a tie).
  const int active = document_->activeClipIndex();
  int reference = -1;
  std::size_t largest = 0;
  for (int candidate : marked) {
    const Skeleton& s = document_->clip(candidate).clip->skeleton;
    const auto size =
        static_cast<std::size_t>(std::count_if(marked.begin(), marked.end(), [&](int i) {
          return sameSkeleton(document_->clip(i).clip->skeleton, s);
        }));
    if (size > largest || (size == largest && candidate == active)) {
      largest = size;
      reference = candidate;
    }
  }
  const Skeleton& skeleton = document_->clip(reference).clip->skeleton;
  std::vector<int> chosen;
  for (int i : marked) {
    if (sameSkeleton(document_->clip(i).clip->skeleton, skeleton)) {
      chosen.push_back(i);
    } else if (skipped) {
      *skipped << QString::fromStdString(document_->clip(i).clip->name);
    }
  }
  return chosen;
}

bool WorkflowController::startTraining() {
  return runTraining(document_->trainingOptions(), tr("Train grammar"));
}

bool WorkflowController::startRetraining(VocabularySet vocabularies, const QString& what) {
  TrainingOptions options = document_->trainingOptions();
  options.fixedVocabularies = std::move(vocabularies);
  return runTraining(std::move(options), what);
}

bool WorkflowController::runTraining(TrainingOptions options, const QString& commandText) {
  if (task_ && task_->isRunning()) return false;
  QStringList skipped;
  const std::vector<int> clips = trainingClips(&skipped);
  if (clips.empty()) {
    report(tr("Nothing to Train On"),
           tr("Mark the clips of one dance genre as training corpus in the corpus browser."));
    return false;
  }
  auto corpusClips = std::make_shared<std::vector<Clip>>();
  for (int i : clips) corpusClips->push_back(*document_->clip(i).clip);
  auto result = std::make_shared<std::shared_ptr<GrammarModel>>();
  task_ = std::make_unique<BackgroundTask>(
      window_, tr("Training the grammar on %n clip(s)", nullptr, static_cast<int>(clips.size())),
      [corpusClips, result, options](const Progress& progress) {
        const Corpus corpus(std::move(*corpusClips));
        TrainingJob job{&corpus, options, progress};
        *result = std::make_shared<GrammarModel>(job.run().model);
      });
  connect(task_.get(), &BackgroundTask::finished, this,
          [this, result, skipped, commandText, count = clips.size()](bool cancelled,
                                                                     const QString& error) {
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
  try {
    const Clip& clip = *document_->clip(source).clip;
    const std::string name = replacing >= 0 ? document_->variation(replacing).variation.name
                                            : document_->nextVariationName(clip.name);
    GeneratedVariation result =
        chaoreo::generateVariation(clip, source, document_->variationParameters(), name);
    document_->undoStack()->push(
        new GenerateVariationCommand(document_, std::move(result), replacing));
    return true;
  } catch (const std::exception& error) {
    report(tr("Could Not Make the Variation"), QString::fromStdString(error.what()));
    return false;
  }
}

// The active variation, with the previews spliced in, is the document's derived clip; the
// timeline follows it and the original stands beside it.
void WorkflowController::showVariation() {
  const int active = document_->activeVariation();
  int shownClip = document_->shownVariationClip();
  if (active < 0) {
    if (shownClip >= 0 && document_->activeClipIndex() == shownClip) {
      const int source = document_->compareClipIndex();
      document_->setActiveClip(source >= 0 ? source : 0);
    }
    return;
  }
  const GeneratedVariation& g = document_->variation(active);
  std::shared_ptr<const Clip> played = document_->playedVariation(active);
  if (!document_->previews().empty()) {
    ProjectVariation withPreview = g.variation;
    for (const ProjectFill& fill : document_->previews()) {
      if (!overlapsFill(withPreview, fill.begin, fill.end)) insertFill(withPreview, fill);
    }
    played = std::make_shared<const Clip>(
        playVariation(*document_->sourceClip(g.variation.sourceClip), withPreview));
  }
  Clip shown = *played;
  shown.name = g.variation.name;
  LoadedClip loaded = makeLoadedClip(std::move(shown));
  const int frame = document_->currentFrame();
  if (shownClip < 0) {
    shownClip = document_->addDerivedClip(std::move(loaded));
  } else {
    document_->replaceClip(shownClip, std::move(loaded));
  }
  const bool switching = document_->activeClipIndex() != shownClip;
  document_->setActiveClip(shownClip);
  document_->setCompareClip(g.variation.sourceClip);
  if (!switching) document_->setCurrentFrame(frame);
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
  for (int t : document_->selectedTransitions()) {
    if (!overlapsFill(variation, t, t + 1)) transitions.push_back(t);
  }
  if (transitions.empty()) {
    report(tr("Nothing to Smooth"), tr("Select transitions that are not smoothed yet."));
    return false;
  }
  document_->setPreviews({});
  struct Outcome {
    std::vector<ProjectFill> fills;
    QStringList failures;
  };
  auto outcome = std::make_shared<Outcome>();
  std::shared_ptr<const GrammarModel> model = document_->sharedModel();
  std::shared_ptr<const Clip> played = document_->playedVariation(active);
  // The same core path as chaoreo-cli smooth, with its defaults (keep the length, the natural
  // fill length but at least 1/3 s).
  SmoothingOptions options;
  options.carryFloor = variation.parameters.placement == "travel";
  const std::shared_ptr<const Clip> source = document_->sourceClip(variation.sourceClip);
  if (source) options.rootStepLimit = largestRootStep(source->motion);
  // The exemplar fill reads the clips the grammar was trained on, as chaoreo-cli smooth does
  // (smoothing_exemplars.h); the open capture clips are the candidates.
  std::vector<std::shared_ptr<const Clip>> capture;
  for (int c = 0; c < document_->clipCount(); ++c) {
    if (!document_->isDerived(c) && document_->clip(c).clip)
      capture.push_back(document_->clip(c).clip);
  }
  task_ = std::make_unique<BackgroundTask>(
      window_, tr("Smoothing %n transition(s)", nullptr, static_cast<int>(transitions.size())),
      [model, played, transitions, options, source, capture, accepted = variation.fills,
       outcome](const Progress& progress) mutable {
        if (source) {
          std::vector<const Clip*> candidates;
          for (const auto& clip : capture) candidates.push_back(clip.get());
          options.exemplars =
              makeExemplarLibrary(*model, chooseExemplarCorpus(*model, candidates, *source));
        }
        for (SmoothedTransition& s :
             smoothTransitions(*model, *played, transitions, options, {}, progress, accepted)) {
          if (s.result) {
            outcome->fills.push_back(std::move(s.result->fill));
          } else {
            outcome->failures
                << tr("frame %1: %2").arg(s.transitionIndex).arg(QString::fromStdString(s.problem));
          }
        }
      });
  connect(task_.get(), &BackgroundTask::finished, this,
          [this, outcome, active](bool cancelled, const QString& error) {
            updateActions();
            document_->setSmoothingFailures(outcome->failures);
            const QStringList& failures = document_->smoothingFailures();
            if (cancelled || !error.isEmpty() || document_->activeVariation() != active) {
              emit statusMessage(cancelled ? tr("Smoothing cancelled") : error);
              emit smoothingFinished(0, static_cast<int>(outcome->failures.size()));
              return;
            }
            const int found = static_cast<int>(outcome->fills.size());
            document_->setPreviews(std::move(outcome->fills));
            QString message = tr("%n fill(s) to preview: Accept or Reject", nullptr, found);
            if (!failures.isEmpty()) {
              message += tr("; not smoothed: %1").arg(failures.join("; "));
            }
            emit statusMessage(message);
            emit smoothingFinished(found, static_cast<int>(failures.size()));
          });
  task_->start();
  updateActions();
  return true;
}

int WorkflowController::acceptPreviews() {
  const int active = document_->activeVariation();
  if (active < 0) return 0;
  std::vector<ProjectFill> fills = document_->previews();
  document_->setPreviews({});
  int accepted = 0;
  for (ProjectFill& fill : fills) {
    if (overlapsFill(document_->variation(active).variation, fill.begin, fill.end)) continue;
    document_->undoStack()->push(new AcceptFillCommand(document_, active, std::move(fill)));
    ++accepted;
  }
  document_->setSelectedTransitions({});
  emit statusMessage(tr("Accepted %n smoothing(s)", nullptr, accepted));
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
  const int active = document_->activeVariation();
  if (active < 0) return;
  const std::vector<int>& order = document_->variation(active).variation.order;
  int best = -1;
  for (int f = 0; f < static_cast<int>(order.size()); ++f) {
    if (best < 0 || std::abs(order[f] - sourceFrame) < std::abs(order[best] - sourceFrame))
      best = f;
  }
  if (best < 0) return;
  const int shownClip = document_->shownVariationClip();
  if (document_->activeClipIndex() != shownClip) document_->setActiveClip(shownClip);
  document_->setCurrentFrame(best);
  emit statusMessage(tr("Source posture %1, played at frame %2").arg(sourceFrame).arg(best));
}

}  // namespace chaoreo
