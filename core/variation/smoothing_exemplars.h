#pragma once
// The corpus the exemplar fill of a smoothing call reads (transition_smoothing.h): the clips
// the grammar was trained on (GrammarModel::settings().sourceFiles), found by path among the
// clips at hand, so that the editor (its open clips) and chaoreo-cli smooth (the model's
// source files, loaded) give the fill the same frames and so the same motion. When none of
// them is at hand (a model trained elsewhere, files moved), the variation's own source clip
// is the corpus: it is motion of the same dancer and skeleton, and the caller says so.
// Both callers read the source files that are not among their clips from disk
// (loadMissingTrainingClips), so one editor with a single take open and the CLI fill alike.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/grammar/grammar_model.h"
#include "core/inbetween/exemplar_library.h"
#include "core/io/clip_loader.h"
#include "core/motion/motion.h"

namespace chaoreo {

struct ExemplarCorpus {
  std::vector<const Clip*> clips;    // in the model's source-file order (or the source alone)
  std::vector<std::string> missing;  // source files of the model not among the candidates
  bool sourceOnly = false;           // none was: the variation's source clip stands in
};

// Whether two paths name the same file (the same text after normalising, or one file on disk).
bool sameClipPath(const std::string& a, const std::string& b);

// Picks, for each of the model's source files, the first candidate whose sourcePath names it
// and whose skeleton has the model's joint count; `source` is used when none matches.
ExemplarCorpus chooseExemplarCorpus(const GrammarModel& model,
                                    std::span<const Clip* const> candidates, const Clip& source);

// The model's source files that no candidate's sourcePath names, read from disk with
// `options`: what the exemplar corpus takes from files that are not open. Files that are gone
// or fail to load are left out (chooseExemplarCorpus then lists them as missing: a smoothing
// still works from the clips at hand).
std::vector<Clip> loadMissingTrainingClips(const GrammarModel& model,
                                           std::span<const Clip* const> candidates,
                                           const ClipLoadOptions& options = {});

// The library built once per smoothing call (shared: the editor hands it to a background task).
std::shared_ptr<const ExemplarLibrary> makeExemplarLibrary(const GrammarModel& model,
                                                           const ExemplarCorpus& corpus);

}  // namespace chaoreo
