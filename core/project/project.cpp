#include "core/project/project.h"

#include <fmt/format.h>

#include <cmath>

namespace chaoreo {
namespace {

std::optional<std::string> validateFill(const ProjectFill& fill, int orderSize,
                                        const std::string& where) {
  if (fill.begin < 0 || fill.begin > fill.end || fill.end > orderSize) {
    return fmt::format("{}: frames [{}, {}) are not inside the variation's {} frames", where,
                       fill.begin, fill.end, orderSize);
  }
  if (fill.rotations.size() != fill.translations.size()) {
    return fmt::format("{}: {} frames of rotations but {} of translations", where,
                       fill.rotations.size(), fill.translations.size());
  }
  for (std::size_t f = 0; f < fill.rotations.size(); ++f) {
    if (fill.rotations[f].size() != fill.rotations.front().size() ||
        fill.translations[f].size() != fill.rotations[f].size()) {
      return fmt::format("{}: frame {} has a different joint count", where, f);
    }
  }
  return std::nullopt;
}

std::optional<std::string> validateVariation(const ProjectVariation& variation, int index,
                                             int clipCount) {
  const std::string where = fmt::format("variation {} (\"{}\")", index, variation.name);
  if (variation.sourceClip < 0 || variation.sourceClip >= clipCount) {
    return fmt::format("{}: source clip {} does not exist (the project has {} clips)", where,
                       variation.sourceClip, clipCount);
  }
  if (variation.order.empty()) return where + ": empty order";
  for (std::size_t i = 0; i < variation.order.size(); ++i) {
    if (variation.order[i] < 0) {
      return fmt::format("{}: order[{}] = {} is negative", where, i, variation.order[i]);
    }
  }
  const int orderSize = static_cast<int>(variation.order.size());
  for (const ProjectTransition& t : variation.transitions) {
    if (t.index < 1 || t.index >= orderSize) {
      return fmt::format("{}: transition at frame {} is outside [1, {})", where, t.index,
                         orderSize);
    }
  }
  int previousEnd = 0;
  for (std::size_t i = 0; i < variation.fills.size(); ++i) {
    const ProjectFill& fill = variation.fills[i];
    const std::string fillWhere = fmt::format("{} fill {}", where, i);
    if (auto problem = validateFill(fill, orderSize, fillWhere)) return problem;
    if (fill.begin < previousEnd) {
      return fillWhere + ": overlaps the previous fill (fills must be sorted and disjoint)";
    }
    previousEnd = fill.end;
  }
  return std::nullopt;
}

}  // namespace

namespace {

std::optional<std::string> validateSoundTrack(const ProjectSoundTrack& t) {
  if (t.path.empty()) return "soundTrack: no file";
  if (!std::isfinite(t.offsetSeconds)) return "soundTrack.offsetSeconds is not finite";
  for (std::size_t i = 0; i < t.beats.size(); ++i) {
    if (!std::isfinite(t.beats[i]) || (i > 0 && t.beats[i] <= t.beats[i - 1]))
      return fmt::format("soundTrack.beats[{}] = {} does not increase", i, t.beats[i]);
  }
  if (!t.beats.empty() && (t.oneBeat < 0 || t.oneBeat >= static_cast<int>(t.beats.size())))
    return fmt::format("soundTrack.oneBeat {} is not one of its {} beats", t.oneBeat,
                       t.beats.size());
  if (!(t.tempoBpm >= 0.0 && t.tempoBpm <= 1000.0))
    return fmt::format("soundTrack.tempoBpm {} is not in 0..1000", t.tempoBpm);
  if (t.beatSource != "detected" && t.beatSource != "tapped" && t.beatSource != "typed")
    return fmt::format("soundTrack.beatSource \"{}\" is not detected, tapped or typed",
                       t.beatSource);
  if (!(t.durationSeconds >= 0.0)) return "soundTrack.durationSeconds is negative";
  return std::nullopt;
}

// Markers and the play range must lie on the clip's frames: a marker past the end would be
// drawn off the timeline and a range past it would loop over frames that do not exist.
std::optional<std::string> validateClipTimeline(const ProjectClip& clip, std::size_t index) {
  const std::string where = fmt::format("clips[{}] (\"{}\")", index, clip.name);
  const int frames = clip.frameCount;
  for (std::size_t m = 0; m < clip.markers.size(); ++m) {
    const int frame = clip.markers[m].frame;
    if (frame < 0 || frame >= frames) {
      return fmt::format("{}: markers[{}].frame = {} is not one of the clip's {} frames", where, m,
                         frame, frames);
    }
  }
  if (!(clip.captureFps == 0.0 || (clip.captureFps > 0.0 && clip.captureFps <= kMaxCaptureFps))) {
    return fmt::format("{}: captureFps = {} is not a frame rate (0 < fps <= {})", where,
                       clip.captureFps, kMaxCaptureFps);
  }
  if (auto problem = dancerProblem(clip.dancer)) return fmt::format("{}: dancer {}", where, *problem);
  if (clip.playRange) {
    const ProjectPlayRange& r = *clip.playRange;
    if (r.in < 0 || r.in > r.out || r.out >= frames) {
      return fmt::format("{}: playRange [{}, {}] is not inside the clip's {} frames (0 to {})",
                         where, r.in, r.out, frames, frames - 1);
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> Project::validate() const {
  const int clipCount = static_cast<int>(clips.size());
  for (std::size_t i = 0; i < clips.size(); ++i) {
    if (auto problem = validateClipTimeline(clips[i], i)) return problem;
  }
  for (int i = 0; i < static_cast<int>(variations.size()); ++i) {
    if (auto problem = validateVariation(variations[i], i, clipCount)) return problem;
  }
  for (std::size_t i = 0; i < vocabularyEdits.size(); ++i) {
    const VocabularyEdit& edit = vocabularyEdits[i];
    const bool needsOne = edit.kind != VocabularyEdit::Kind::Merge;
    if ((needsOne && edit.states.size() != 1) || (!needsOne && edit.states.size() < 2)) {
      return fmt::format("vocabulary edit {}: {} states for a {}", i, edit.states.size(),
                         needsOne ? "rename or delete (needs 1)" : "merge (needs 2 or more)");
    }
    for (int s : edit.states) {
      if (s < 0) return fmt::format("vocabulary edit {}: negative state {}", i, s);
    }
  }
  if (view.activeClip < -1 || view.activeClip >= clipCount) {
    return fmt::format("view: active clip {} does not exist", view.activeClip);
  }
  if (view.activeVariation < -1 || view.activeVariation >= static_cast<int>(variations.size())) {
    return fmt::format("view: active variation {} does not exist", view.activeVariation);
  }
  if (!view.editor.is_object()) return "view: editor state is not a JSON object";
  if (soundTrack) return validateSoundTrack(*soundTrack);
  return std::nullopt;
}

}  // namespace chaoreo
