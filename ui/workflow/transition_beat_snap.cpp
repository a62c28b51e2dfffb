#include "ui/workflow/transition_beat_snap.h"

#include <QCoreApplication>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <map>

#include "core/audio/beat_grid.h"
#include "core/variation/abrupt_transition.h"
#include "core/variation/transition_snapping.h"
#include "core/variation/variation_generation.h"
#include "ui/commands/set_variation_order_command.h"
#include "ui/document/document.h"

namespace chaoreo {
namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("TransitionBeatSnap", text);
}

// "1 transition" / "3 transitions": `one` for 1, `many` (with %1) otherwise.
QString counted(int n, const char* one, const char* many) {
  return n == 1 ? tr(one) : tr(many).arg(n);
}

// The output frame of `variation` (unfilled order) that plays as frame `played`, or -1 when
// that frame is inside a fill. playedFrameOf only ever grows with the frame.
int outputFrameOf(const ProjectVariation& variation, int played) {
  int low = 0, high = static_cast<int>(variation.order.size());
  while (low < high) {
    const int mid = (low + high) / 2;
    if (playedFrameOf(variation, mid) < played) {
      low = mid + 1;
    } else {
      high = mid;
    }
  }
  if (low >= static_cast<int>(variation.order.size()) || playedFrameOf(variation, low) != played ||
      overlapsFill(variation, low, low + 1)) {
    return -1;
  }
  return low;
}

}  // namespace

TransitionBeatSnap snapSelectedTransitionsToBeats(Document& document) {
  const int active = document.activeVariation();
  if (active < 0) return {nullptr, tr("No variation shown: generate one first.")};
  const SoundTrack* track = document.soundTrack();
  if (!track || track->saved.beats.empty()) {
    return {nullptr, tr("No beats to snap to: open the sound track first (File > Open Sound "
                        "Track).")};
  }
  if (document.selectedTransitions().empty()) {
    return {nullptr, tr("No transition selected: click the ticks to snap on the variation track.")};
  }
  const ProjectVariation& v = document.variation(active).variation;
  const auto source = document.sourceClip(v.sourceClip);
  const auto played = document.playedVariation(active);
  if (!source || !played) return {nullptr, tr("The variation's source clip is not open.")};

  // The beats where the timeline shows them over the variation, as output frames.
  std::vector<int> targets;
  for (const BeatFrame& b :
       beatFrames(track->beatGrid(), played->motion.frameTime(), played->motion.frameCount())) {
    if (const int f = outputFrameOf(v, b.frame); f >= 0) targets.push_back(f);
  }
  if (targets.size() < 2)
    return {nullptr, tr("The music has fewer than two beats over the dance.")};
  // At most one beat away: the median beat period in frames.
  std::vector<int> gaps;
  for (std::size_t k = 1; k < targets.size(); ++k) gaps.push_back(targets[k] - targets[k - 1]);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  const int maxShift = std::max(1, gaps[gaps.size() / 2]);
  std::vector<FrameSpan> locked;
  for (const ProjectFill& f : v.fills) locked.push_back({f.begin, std::max(f.end, f.begin + 1)});

  const SnappedOrder snapped =
      snapTransitionsToFrames(v.order, source->motion.frameCount(), document.selectedTransitions(),
                              {.targets = targets, .maxShift = maxShift, .locked = locked});
  std::map<TransitionSnap::Outcome, int> counts;
  std::vector<int> selection;
  for (const TransitionSnap& s : snapped.snaps) {
    ++counts[s.outcome];
    selection.push_back(s.to);
  }
  using Outcome = TransitionSnap::Outcome;
  const int moved = counts[Outcome::Moved];
  QStringList parts;
  parts << counted(moved, "1 transition moved onto a beat", "%1 transitions moved onto beats");
  if (const int n = counts[Outcome::AlreadyOnTarget]) parts << tr("%1 already on a beat").arg(n);
  if (const int n = counts[Outcome::Locked])
    parts << tr("%1 kept (smoothed, or beside a fill)").arg(n);
  if (const int n = counts[Outcome::SourceEnds])
    parts << tr("%1 kept (the source ends before the beat)").arg(n);
  if (const int n = counts[Outcome::NoTargetNear])
    parts << tr("%1 kept (no beat before the next transition)").arg(n);
  TransitionBeatSnap result{nullptr, parts.join("; ")};
  if (moved == 0) return result;

  const TransitionScoring scoring = toVariationSettings(v.parameters).scoring;
  VariationOrder after{snapped.order, {}, std::move(selection)};
  for (const AbruptTransition& t : findAbruptTransitions(*source, snapped.order, scoring))
    after.transitions.push_back({t.index, t.from, t.to, t.difference.score, t.jarring});
  VariationOrder before{v.order, v.transitions, document.selectedTransitions()};
  result.command = std::make_unique<SetVariationOrderCommand>(
      &document, active, std::move(before), std::move(after),
      counted(moved, "Snap 1 Transition to a Beat", "Snap %1 Transitions to Beats"));
  return result;
}

}  // namespace chaoreo
