#include "core/variation/smoothing_exemplars.h"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <system_error>

namespace chaoreo {

bool sameClipPath(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return false;
  namespace fs = std::filesystem;
  if (fs::path(a).lexically_normal() == fs::path(b).lexically_normal()) return true;
  std::error_code error;
  const bool same = fs::equivalent(a, b, error);
  return !error && same;
}

ExemplarCorpus chooseExemplarCorpus(const GrammarModel& model,
                                    std::span<const Clip* const> candidates, const Clip& source) {
  ExemplarCorpus corpus;
  for (const std::string& file : model.settings().sourceFiles) {
    const Clip* found = nullptr;
    for (const Clip* clip : candidates) {
      if (clip && clip->motion.jointCount() == model.jointCount() &&
          sameClipPath(clip->sourcePath, file)) {
        found = clip;
        break;
      }
    }
    if (found) {
      corpus.clips.push_back(found);
    } else {
      corpus.missing.push_back(file);
    }
  }
  if (corpus.clips.empty()) {
    corpus.clips.push_back(&source);
    corpus.sourceOnly = true;
  }
  return corpus;
}

std::vector<Clip> loadMissingTrainingClips(const GrammarModel& model,
                                           std::span<const Clip* const> candidates,
                                           const ClipLoadOptions& options) {
  std::vector<Clip> clips;
  for (const std::string& file : model.settings().sourceFiles) {
    const bool atHand = std::any_of(candidates.begin(), candidates.end(), [&](const Clip* clip) {
      return clip && sameClipPath(clip->sourcePath, file);
    });
    std::error_code error;
    if (atHand || !std::filesystem::exists(file, error)) continue;
    try {
      clips.push_back(loadClip(file, options));
    } catch (const std::exception&) {
      // Listed as missing by chooseExemplarCorpus; the fill uses the clips at hand.
    }
  }
  return clips;
}

std::shared_ptr<const ExemplarLibrary> makeExemplarLibrary(const GrammarModel& model,
                                                           const ExemplarCorpus& corpus) {
  return std::make_shared<const ExemplarLibrary>(model, std::span<const Clip* const>(corpus.clips));
}

}  // namespace chaoreo
