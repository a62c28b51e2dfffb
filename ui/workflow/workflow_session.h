#pragma once
// The variation workflow's part of the document: the grammar model, the variations made from
// clips (with their trajectories for the attractor view), their accepted fills, the selected
// transitions and a fill being previewed. Widgets read it and listen to its signals; edits go
// through the undo commands in this folder (GenerateVariationCommand, AcceptFillCommand...),
// which call the mutators below. Selection and previews are navigation, not edits.

#include <QObject>
#include <QUndoStack>
#include <memory>
#include <optional>
#include <vector>

#include "core/grammar/grammar_model.h"
#include "core/motion/motion.h"
#include "core/project/project.h"
#include "core/project/variation_generation.h"

namespace chaoreo {

class WorkflowSession : public QObject {
  Q_OBJECT

 public:
  explicit WorkflowSession(QUndoStack* undoStack, QObject* parent = nullptr);

  QUndoStack* undoStack() const { return undoStack_; }

  // --- model ---
  const GrammarModel* model() const { return model_.get(); }
  std::shared_ptr<const GrammarModel> sharedModel() const { return model_; }
  void setModel(std::shared_ptr<const GrammarModel> model);

  // --- source clips (by the project's clip index; the editor registers them) ---
  void setSourceClip(int index, std::shared_ptr<const Clip> clip);
  std::shared_ptr<const Clip> sourceClip(int index) const;
  // Forgets the model, every clip and every variation (a new or opened project).
  void clear();

  // --- variations ---
  int variationCount() const { return static_cast<int>(variations_.size()); }
  const GeneratedVariation& variation(int index) const { return variations_.at(index).data; }
  // The variation as it plays (order plus accepted fills), rebuilt when fills change.
  std::shared_ptr<const Clip> playedVariation(int index) const;
  // Inserts at `index` (0..count) and makes it active.
  void insertVariation(int index, GeneratedVariation variation);
  void removeVariation(int index);
  int activeVariation() const { return active_; }
  void setActiveVariation(int index);  // -1 for none; out of range is ignored

  // --- fills of one variation (positions into its sorted fill list) ---
  int insertFill(int variation, ProjectFill fill);  // returns the position
  ProjectFill removeFill(int variation, int position);

  // --- selection of transitions of the active variation (output frames) ---
  const std::vector<int>& selectedTransitions() const { return selection_; }
  void setSelectedTransitions(std::vector<int> frames);
  // Selects every jarring transition of the active variation not already filled.
  void selectJarring();

  // --- previews: fills found by Smooth, not yet accepted (drawn hatched on the track) ---
  const std::vector<ProjectFill>& previews() const { return previews_; }
  void setPreviews(std::vector<ProjectFill> fills);

  // Replaces everything with a loaded project's variations (clips must be registered first).
  // Throws std::out_of_range if a variation's source clip is not registered.
  void restore(const std::vector<ProjectVariation>& variations, int active,
               std::vector<int> selection);
  std::vector<ProjectVariation> projectVariations() const;

 signals:
  void modelChanged();
  void variationsChanged();          // inserted or removed
  void variationChanged(int index);  // its fills changed
  void activeVariationChanged(int index);
  void selectionChanged();
  void previewChanged();

 private:
  struct Entry {
    GeneratedVariation data;
    std::shared_ptr<const Clip> played;
  };
  void replay(Entry& entry) const;

  QUndoStack* undoStack_;
  std::shared_ptr<const GrammarModel> model_;
  std::vector<std::shared_ptr<const Clip>> sources_;
  std::vector<Entry> variations_;
  int active_ = -1;
  std::vector<int> selection_;
  std::vector<ProjectFill> previews_;
};

}  // namespace chaoreo
