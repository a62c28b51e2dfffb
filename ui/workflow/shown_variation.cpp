#include "ui/workflow/shown_variation.h"

#include <cstdlib>

#include "ui/document/document.h"

namespace chaoreo {

void showActiveVariation(Document& document) {
  const int active = document.activeVariation();
  int shownClip = document.shownVariationClip();
  if (active < 0) {
    if (shownClip >= 0 && document.activeClipIndex() == shownClip) {
      const int source = document.compareClipIndex();
      document.setActiveClip(source >= 0 ? source : 0);
    }
    return;
  }
  const GeneratedVariation& g = document.variation(active);
  std::shared_ptr<const Clip> played = document.playedVariation(active);
  if (!document.previews().empty()) {
    ProjectVariation withPreview = g.variation;
    for (const ProjectFill& fill : document.previews()) {
      if (!overlapsFill(withPreview, fill.begin, fill.end)) insertFill(withPreview, fill);
    }
    played = std::make_shared<const Clip>(
        playVariation(*document.sourceClip(g.variation.sourceClip), withPreview));
  }
  Clip shown = *played;
  shown.name = g.variation.name;
  LoadedClip loaded = makeLoadedClip(std::move(shown));
  const int frame = document.currentFrame();
  if (shownClip < 0) {
    shownClip = document.addDerivedClip(std::move(loaded));
  } else {
    document.replaceClip(shownClip, std::move(loaded));
  }
  const bool switching = document.activeClipIndex() != shownClip;
  document.setActiveClip(shownClip);
  document.setCompareClip(g.variation.sourceClip);
  if (!switching) document.setCurrentFrame(frame);
}

int nearestOutputFrame(const Document& document, int sourceFrame) {
  const int active = document.activeVariation();
  if (active < 0) return -1;
  const std::vector<int>& order = document.variation(active).variation.order;
  int best = -1;
  for (int f = 0; f < static_cast<int>(order.size()); ++f) {
    if (best < 0 || std::abs(order[f] - sourceFrame) < std::abs(order[best] - sourceFrame))
      best = f;
  }
  return best;
}

}  // namespace chaoreo
