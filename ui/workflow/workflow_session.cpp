#include "ui/workflow/workflow_session.h"

#include <algorithm>
#include <stdexcept>

namespace chaoreo {

WorkflowSession::WorkflowSession(QUndoStack* undoStack, QObject* parent)
    : QObject(parent), undoStack_(undoStack) {}

void WorkflowSession::setModel(std::shared_ptr<const GrammarModel> model) {
  model_ = std::move(model);
  emit modelChanged();
}

void WorkflowSession::setSourceClip(int index, std::shared_ptr<const Clip> clip) {
  if (index < 0) return;
  if (index >= static_cast<int>(sources_.size())) sources_.resize(index + 1);
  sources_[index] = std::move(clip);
}

std::shared_ptr<const Clip> WorkflowSession::sourceClip(int index) const {
  if (index < 0 || index >= static_cast<int>(sources_.size())) return nullptr;
  return sources_[index];
}

void WorkflowSession::clear() {
  sources_.clear();
  restore({}, -1, {});
  setModel(nullptr);
}

void WorkflowSession::replay(Entry& entry) const {
  const auto source = sourceClip(entry.data.variation.sourceClip);
  if (!source) throw std::out_of_range("the variation's source clip is not open");
  entry.played = std::make_shared<const Clip>(playVariation(*source, entry.data.variation));
}

std::shared_ptr<const Clip> WorkflowSession::playedVariation(int index) const {
  return variations_.at(index).played;
}

void WorkflowSession::insertVariation(int index, GeneratedVariation variation) {
  Entry entry{std::move(variation), nullptr};
  replay(entry);
  index = std::clamp(index, 0, variationCount());
  variations_.insert(variations_.begin() + index, std::move(entry));
  emit variationsChanged();
  setActiveVariation(index);
}

void WorkflowSession::removeVariation(int index) {
  variations_.erase(variations_.begin() + index);
  // The active index is fixed before anyone hears of the removal (views read it at once).
  const bool activeRemoved = active_ == index || active_ >= variationCount();
  if (activeRemoved) {
    active_ = -1;
  } else if (active_ > index) {
    --active_;
  }
  emit variationsChanged();
  if (activeRemoved) {
    active_ = -2;  // force the signal
    setActiveVariation(variationCount() - 1);
  }
}

void WorkflowSession::setActiveVariation(int index) {
  if (index < -1 || index >= variationCount() || index == active_) return;
  active_ = index;
  selection_.clear();
  previews_.clear();
  emit activeVariationChanged(active_);
  emit selectionChanged();
  emit previewChanged();
}

int WorkflowSession::insertFill(int variation, ProjectFill fill) {
  Entry& entry = variations_.at(variation);
  const int position = chaoreo::insertFill(entry.data.variation, std::move(fill));
  replay(entry);
  emit variationChanged(variation);
  return position;
}

ProjectFill WorkflowSession::removeFill(int variation, int position) {
  Entry& entry = variations_.at(variation);
  auto& fills = entry.data.variation.fills;
  ProjectFill removed = fills.at(position);
  fills.erase(fills.begin() + position);
  replay(entry);
  emit variationChanged(variation);
  return removed;
}

void WorkflowSession::setSelectedTransitions(std::vector<int> frames) {
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  if (frames == selection_) return;
  selection_ = std::move(frames);
  emit selectionChanged();
}

void WorkflowSession::selectJarring() {
  if (active_ < 0) return;
  const ProjectVariation& v = variations_[active_].data.variation;
  std::vector<int> frames;
  for (const ProjectTransition& t : v.transitions) {
    if (t.jarring && !overlapsFill(v, t.index, t.index + 1)) frames.push_back(t.index);
  }
  setSelectedTransitions(std::move(frames));
}

void WorkflowSession::setPreviews(std::vector<ProjectFill> fills) {
  previews_ = std::move(fills);
  emit previewChanged();
}

void WorkflowSession::restore(const std::vector<ProjectVariation>& variations, int active,
                              std::vector<int> selection) {
  std::vector<Entry> entries;
  for (const ProjectVariation& v : variations) {
    const auto source = sourceClip(v.sourceClip);
    if (!source) throw std::out_of_range("a variation's source clip is not open");
    // The trajectories are not stored; the same parameters give the same ones bit for bit.
    GeneratedVariation g = generateVariation(*source, v.sourceClip, v.parameters, v.name);
    g.variation = v;
    Entry entry{std::move(g), nullptr};
    replay(entry);
    entries.push_back(std::move(entry));
  }
  variations_ = std::move(entries);
  emit variationsChanged();
  active_ = -2;
  setActiveVariation(std::clamp(active, -1, variationCount() - 1));
  setSelectedTransitions(std::move(selection));
}

std::vector<ProjectVariation> WorkflowSession::projectVariations() const {
  std::vector<ProjectVariation> out;
  for (const Entry& e : variations_) out.push_back(e.data.variation);
  return out;
}

}  // namespace chaoreo
