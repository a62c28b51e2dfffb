#include "ui/document/document.h"

#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace chaoreo {

std::vector<DocumentVariation> replayVariations(const std::vector<ProjectVariation>& variations,
                                                const std::vector<LoadedClip>& clips) {
  std::vector<DocumentVariation> out;
  for (const ProjectVariation& v : variations) {
    if (v.sourceClip < 0 || v.sourceClip >= static_cast<int>(clips.size()) ||
        !clips[static_cast<std::size_t>(v.sourceClip)].clip) {
      throw std::out_of_range("a variation's source clip is not open");
    }
    const Clip& source = *clips[static_cast<std::size_t>(v.sourceClip)].clip;
    // The trajectories are not stored; the same parameters give the same ones bit for bit.
    GeneratedVariation g = generateVariation(source, v.sourceClip, v.parameters, v.name);
    g.variation = v;
    auto played = std::make_shared<const Clip>(playVariation(source, g.variation));
    out.push_back({std::move(g), std::move(played)});
  }
  return out;
}

Document::Document(QObject* parent) : QObject(parent) {
  trainingOptions_.threads = 0;  // all cores
  connect(&undoStack_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

// --- file -------------------------------------------------------------------------------

void Document::setFileName(const QString& fileName) {
  if (fileName == fileName_) return;
  fileName_ = fileName;
  emit fileNameChanged();
}

QString Document::displayName() const {
  return fileName_.isEmpty() ? tr("Untitled") : QFileInfo(fileName_).completeBaseName();
}

void Document::clear() {
  emit aboutToClear();
  undoStack_.clear();
  entries_.clear();
  active_ = -1;
  compare_ = -1;
  frame_ = 0;
  emit cleared();
  // The model and variations go with the clips they were made from.
  modelPath_.clear();
  setSoundTrack(std::nullopt);
  restoreVariations({}, -1, {});
  setModel(nullptr);
  setSmoothingChoice({});
  emit compareClipChanged(-1);
  emit activeClipChanged(-1);
  emit playRangeChanged(PlayRange{});
  emit markersChanged();
  emit currentFrameChanged(0);
}

// --- sound track ------------------------------------------------------------------------

void Document::setSoundTrack(std::optional<SoundTrack> track) {
  if (!track && !soundTrack_) return;
  soundTrack_ = std::move(track);
  emit soundTrackChanged();
}

void Document::setSoundTrackTiming(double offsetSeconds, int oneBeat) {
  if (!soundTrack_) return;
  ProjectSoundTrack& saved = soundTrack_->saved;
  if (saved.offsetSeconds == offsetSeconds && saved.oneBeat == oneBeat) return;
  saved.offsetSeconds = offsetSeconds;
  saved.oneBeat = oneBeat;
  emit soundTrackChanged();
}

void Document::setSoundTrackWaveform(const std::filesystem::path& path,
                                     std::shared_ptr<const WaveformSummary> waveform) {
  if (!soundTrack_ || soundTrack_->saved.path != path) return;
  soundTrack_->waveform = std::move(waveform);
  emit soundTrackChanged();
}

// --- clips ------------------------------------------------------------------------------

int Document::addClip(LoadedClip clip) {
  Entry entry;
  const int frames = clip.clip ? clip.clip->motion.frameCount() : 0;
  entry.range = {0, std::max(frames - 1, 0)};
  entry.headerFrameTime = clip.clip ? clip.clip->motion.frameTime() : 0.0;
  entry.loaded = std::move(clip);
  entries_.push_back(std::move(entry));
  const int index = clipCount() - 1;
  emit clipAdded(index);
  if (active_ < 0) setActiveClip(index);
  return index;
}

int Document::addDerivedClip(LoadedClip clip) {
  const int index = addClip(std::move(clip));
  entries_[index].training = false;
  entries_[index].derived = true;
  emit clipChanged(index);
  return index;
}

void Document::replaceClip(int index, LoadedClip clip) {
  if (index < 0 || index >= clipCount()) return;
  Entry& entry = entries_[index];
  const int frames = clip.clip ? clip.clip->motion.frameCount() : 0;
  entry.loaded = std::move(clip);
  entry.range.in = std::clamp(entry.range.in, 0, std::max(frames - 1, 0));
  entry.range.out = std::clamp(entry.range.out, entry.range.in, std::max(frames - 1, 0));
  emit clipChanged(index);
  if (index == active_ || index == compare_) {
    if (index == active_) emit playRangeChanged(entry.range);
    const int frame = frame_;
    frame_ = -1;  // the posture at this frame changed: redraw
    setCurrentFrame(frame);
  }
}

double Document::headerFramesPerSecond(int index) const {
  const double t = entries_.at(index).headerFrameTime;
  return t > 0.0 ? 1.0 / t : 0.0;
}

void Document::setCaptureRate(int index, double framesPerSecond) {
  if (index < 0 || index >= clipCount() || entries_[index].derived) return;
  if (!(framesPerSecond == 0.0 || (framesPerSecond > 0.0 && framesPerSecond <= kMaxCaptureFps)))
    return;
  Entry& entry = entries_[index];
  const double frameTime = framesPerSecond > 0.0 ? 1.0 / framesPerSecond : entry.headerFrameTime;
  entry.captureFps = framesPerSecond;
  if (!entry.loaded.clip || frameTime <= 0.0 ||
      entry.loaded.clip->motion.frameTime() == frameTime) {
    return;
  }
  // The motion is shared (loader threads, commands): a retimed copy replaces it.
  auto retimed = std::make_shared<Clip>(*entry.loaded.clip);
  retimed->motion.setFrameTime(frameTime);
  replaceClip(index, LoadedClip{std::move(retimed), entry.loaded.extent});
  for (int v = 0; v < variationCount(); ++v) {
    if (variations_[v].data.variation.sourceClip != index) continue;
    replay(variations_[v]);
    emit variationChanged(v);
  }
}

void Document::setDancer(int index, ProjectDancer dancer) {
  if (index < 0 || index >= clipCount() || entries_[index].derived) return;
  if (dancerProblem(dancer) || entries_[index].dancer == dancer) return;
  entries_[index].dancer = std::move(dancer);
  emit dancerChanged(index);
}

QString Document::dancerName(int index) const {
  const Entry& entry = entries_.at(index);
  if (!entry.dancer.name.empty()) return QString::fromStdString(entry.dancer.name);
  return entry.loaded.clip ? QString::fromStdString(entry.loaded.clip->name) : QString();
}

std::shared_ptr<const Clip> Document::sourceClip(int index) const {
  if (index < 0 || index >= clipCount() || entries_[index].derived) return nullptr;
  return entries_[index].loaded.clip;
}

void Document::setTraining(int index, bool training) {
  if (index < 0 || index >= clipCount() || entries_[index].training == training) return;
  if (training && entries_[index].derived) return;
  entries_[index].training = training;
  emit clipChanged(index);
}

const LoadedClip* Document::activeClip() const {
  const Entry* entry = activeEntry();
  return entry ? &entry->loaded : nullptr;
}

Document::Entry* Document::activeEntry() {
  return active_ >= 0 ? &entries_[active_] : nullptr;
}
const Document::Entry* Document::activeEntry() const {
  return active_ >= 0 ? &entries_[active_] : nullptr;
}

void Document::setActiveClip(int index) {
  if (index < 0 || index >= clipCount() || index == active_) return;
  const double seconds = active_ >= 0 ? frame_ * frameTime() : 0.0;
  active_ = index;
  if (compare_ == index) {
    compare_ = -1;
    emit compareClipChanged(-1);
  }
  emit activeClipChanged(index);
  emit playRangeChanged(playRange());
  emit markersChanged();
  frame_ = -1;  // force the signal: the posture changed even when the number did not
  setCurrentFrame(static_cast<int>(std::lround(seconds / frameTime())));
}

void Document::setCompareClip(int index) {
  if (index >= clipCount() || index == active_) index = -1;
  if (index < -1) index = -1;
  if (index == compare_) return;
  compare_ = index;
  emit compareClipChanged(index);
}

// --- time -------------------------------------------------------------------------------

int Document::frameCount() const {
  const LoadedClip* loaded = activeClip();
  return loaded ? loaded->clip->motion.frameCount() : 0;
}

double Document::frameTime() const {
  const LoadedClip* loaded = activeClip();
  const double t = loaded ? loaded->clip->motion.frameTime() : 0.0;
  return t > 0.0 ? t : 1.0 / 30.0;
}

void Document::setCurrentFrame(int frame) {
  frame = std::clamp(frame, 0, std::max(frameCount() - 1, 0));
  if (frame == frame_) return;
  frame_ = frame;
  emit currentFrameChanged(frame);
}

PlayRange Document::playRange() const {
  const Entry* entry = activeEntry();
  return entry ? entry->range : PlayRange{};
}

void Document::setPlayRange(PlayRange range) {
  Entry* entry = activeEntry();
  if (!entry) return;
  const int last = std::max(frameCount() - 1, 0);
  range.in = std::clamp(range.in, 0, last);
  range.out = std::clamp(range.out, range.in, last);
  if (range == entry->range) return;
  entry->range = range;
  emit playRangeChanged(range);
}

const std::vector<TimelineMarker>& Document::markers() const {
  static const std::vector<TimelineMarker> none;
  const Entry* entry = activeEntry();
  return entry ? entry->markers : none;
}

void Document::restoreClipTimeline(int index, PlayRange range,
                                   std::vector<TimelineMarker> markers) {
  if (index < 0 || index >= clipCount()) return;
  Entry& entry = entries_[index];
  const LoadedClip& loaded = entry.loaded;
  const int last = std::max((loaded.clip ? loaded.clip->motion.frameCount() : 0) - 1, 0);
  range.in = std::clamp(range.in, 0, last);
  range.out = std::clamp(range.out, range.in, last);
  std::stable_sort(
      markers.begin(), markers.end(),
      [](const TimelineMarker& a, const TimelineMarker& b) { return a.frame < b.frame; });
  entry.range = range;
  entry.markers = std::move(markers);
  if (index == active_) {
    emit playRangeChanged(entry.range);
    emit markersChanged();
  }
}

int Document::insertMarker(TimelineMarker marker) {
  Entry* entry = activeEntry();
  if (!entry) return -1;
  auto at = std::upper_bound(entry->markers.begin(), entry->markers.end(), marker.frame,
                             [](int frame, const TimelineMarker& m) { return frame < m.frame; });
  const int position = static_cast<int>(at - entry->markers.begin());
  entry->markers.insert(at, std::move(marker));
  emit markersChanged();
  return position;
}

void Document::removeMarker(int position) {
  Entry* entry = activeEntry();
  if (!entry || position < 0 || position >= static_cast<int>(entry->markers.size())) return;
  entry->markers.erase(entry->markers.begin() + position);
  emit markersChanged();
}

void Document::renameMarker(int position, QString label) {
  Entry* entry = activeEntry();
  if (!entry || position < 0 || position >= static_cast<int>(entry->markers.size())) return;
  entry->markers[static_cast<std::size_t>(position)].label = std::move(label);
  emit markersChanged();
}

// --- model and parameters ---------------------------------------------------------------

void Document::setModel(std::shared_ptr<const GrammarModel> model) {
  model_ = std::move(model);
  emit modelChanged();
}

void Document::setVariationParameters(const VariationParameters& parameters) {
  if (parameters == parameters_) return;
  parameters_ = parameters;
  emit variationParametersChanged();
}

void Document::setSmoothingChoice(const SmoothingChoice& choice) {
  if (choice == smoothing_) return;
  smoothing_ = choice;
  emit smoothingChoiceChanged();
}

std::string Document::nextVariationName(const std::string& clipName) {
  return "variation " + std::to_string(++variationsMade_) + " of " + clipName;
}

// --- variations -------------------------------------------------------------------------

void Document::replay(DocumentVariation& entry) const {
  const auto source = sourceClip(entry.data.variation.sourceClip);
  if (!source) throw std::out_of_range("the variation's source clip is not open");
  entry.played = std::make_shared<const Clip>(playVariation(*source, entry.data.variation));
}

std::shared_ptr<const Clip> Document::playedVariation(int index) const {
  return variations_.at(index).played;
}

void Document::insertVariation(int index, GeneratedVariation variation) {
  DocumentVariation entry{std::move(variation), nullptr};
  replay(entry);
  index = std::clamp(index, 0, variationCount());
  variations_.insert(variations_.begin() + index, std::move(entry));
  emit variationsChanged();
  setActiveVariation(index);
}

void Document::removeVariation(int index) {
  variations_.erase(variations_.begin() + index);
  // The active index is fixed before anyone hears of the removal (views read it at once).
  const bool activeRemoved = activeVariation_ == index || activeVariation_ >= variationCount();
  if (activeRemoved) {
    activeVariation_ = -1;
  } else if (activeVariation_ > index) {
    --activeVariation_;
  }
  emit variationsChanged();
  if (activeRemoved) {
    activeVariation_ = -2;  // force the signal
    setActiveVariation(variationCount() - 1);
  }
}

void Document::setActiveVariation(int index) {
  if (index < -1 || index >= variationCount() || index == activeVariation_) return;
  activeVariation_ = index;
  selection_.clear();
  previews_.clear();
  emit activeVariationChanged(activeVariation_);
  emit selectionChanged();
  emit previewChanged();
}

void Document::restoreVariations(std::vector<DocumentVariation> variations, int active,
                                 std::vector<int> selection) {
  variations_ = std::move(variations);
  // The old index means nothing in the new list: views rebuilding on variationsChanged read
  // the active variation (opening a project over one with a variation threw out_of_range).
  activeVariation_ = -1;
  emit variationsChanged();
  activeVariation_ = -2;
  setActiveVariation(std::clamp(active, -1, variationCount() - 1));
  setSelectedTransitions(std::move(selection));
}

std::vector<ProjectVariation> Document::projectVariations() const {
  std::vector<ProjectVariation> out;
  for (const DocumentVariation& e : variations_) out.push_back(e.data.variation);
  return out;
}

int Document::shownVariationClip() const {
  // The editor makes one derived clip, the first time a variation is shown.
  for (int i = 0; i < clipCount(); ++i) {
    if (entries_[i].derived) return i;
  }
  return -1;
}

void Document::setVariationOrder(int variation, std::vector<int> order,
                                 std::vector<ProjectTransition> transitions) {
  DocumentVariation& entry = variations_.at(variation);
  if (order.size() != entry.data.variation.order.size()) {
    throw std::invalid_argument("a variation's new order must keep its length");
  }
  // Into a copy first: a replay that throws (an order entry off the source) changes nothing.
  DocumentVariation changed = entry;
  changed.data.variation.order = std::move(order);
  changed.data.variation.transitions = std::move(transitions);
  replay(changed);
  entry = std::move(changed);
  emit variationChanged(variation);
  // Fills previewed for the old seams would be spliced where the seams no longer are.
  if (variation == activeVariation_ && !previews_.empty()) setPreviews({});
}

int Document::insertFill(int variation, ProjectFill fill) {
  DocumentVariation& entry = variations_.at(variation);
  const int position = chaoreo::insertFill(entry.data.variation, std::move(fill));
  replay(entry);
  emit variationChanged(variation);
  return position;
}

ProjectFill Document::removeFill(int variation, int position) {
  DocumentVariation& entry = variations_.at(variation);
  auto& fills = entry.data.variation.fills;
  ProjectFill removed = fills.at(position);
  fills.erase(fills.begin() + position);
  replay(entry);
  emit variationChanged(variation);
  return removed;
}

std::vector<int> Document::insertFills(int variation, std::vector<ProjectFill> fills) {
  DocumentVariation& entry = variations_.at(variation);
  // Into a copy first, so that an overlap found half way leaves the variation as it was.
  ProjectVariation changed = entry.data.variation;
  std::vector<int> begins;
  for (ProjectFill& fill : fills) {
    begins.push_back(fill.begin);
    chaoreo::insertFill(changed, std::move(fill));
  }
  // Fills never share a first frame (an insert fill occupies its seam's frame), so each is
  // found again by it once all are in.
  std::vector<int> positions;
  for (int begin : begins) {
    const auto& all = changed.fills;
    const auto at = std::find_if(all.begin(), all.end(),
                                 [begin](const ProjectFill& f) { return f.begin == begin; });
    positions.push_back(static_cast<int>(at - all.begin()));
  }
  std::sort(positions.begin(), positions.end());
  std::swap(entry.data.variation.fills, changed.fills);
  try {
    replay(entry);
  } catch (...) {
    std::swap(entry.data.variation.fills, changed.fills);
    throw;
  }
  emit variationChanged(variation);
  return positions;
}

std::vector<ProjectFill> Document::removeFills(int variation, const std::vector<int>& positions) {
  DocumentVariation& entry = variations_.at(variation);
  auto& fills = entry.data.variation.fills;
  std::vector<int> descending = positions;
  std::sort(descending.begin(), descending.end(), std::greater<>());
  descending.erase(std::unique(descending.begin(), descending.end()), descending.end());
  for (int p : descending) (void)fills.at(p);  // all valid before anything is taken out
  std::vector<ProjectFill> removed;
  for (int p : descending) {
    removed.push_back(std::move(fills[p]));
    fills.erase(fills.begin() + p);
  }
  std::reverse(removed.begin(), removed.end());
  replay(entry);
  emit variationChanged(variation);
  return removed;
}

void Document::setSelectedTransitions(std::vector<int> frames) {
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  if (frames == selection_) return;
  selection_ = std::move(frames);
  emit selectionChanged();
}

void Document::selectJarring() {
  if (activeVariation_ < 0) return;
  const ProjectVariation& v = variations_[activeVariation_].data.variation;
  std::vector<int> frames;
  for (const ProjectTransition& t : v.transitions) {
    if (t.jarring && !overlapsFill(v, t.index, t.index + 1)) frames.push_back(t.index);
  }
  setSelectedTransitions(std::move(frames));
}

QStringList Document::smoothingFailures() const {
  QStringList lines;
  for (const SmoothingFailure& f : smoothingFailures_)
    lines << tr("frame %1: %2").arg(f.transitionIndex).arg(f.problem);
  return lines;
}

QString Document::smoothingFailure(int transitionIndex) const {
  for (const SmoothingFailure& f : smoothingFailures_) {
    if (f.transitionIndex == transitionIndex) return f.problem;
  }
  return {};
}

void Document::setSmoothingFailures(std::vector<SmoothingFailure> failures) {
  smoothingFailures_ = std::move(failures);
}

void Document::setPreviews(std::vector<ProjectFill> fills) {
  previews_ = std::move(fills);
  emit previewChanged();
}

}  // namespace chaoreo
