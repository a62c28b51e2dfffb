#pragma once
// Which of the document's clips Train uses: those marked as training corpus, not derived, and
// sharing one skeleton (sameSkeleton) — the one most marked clips have, the active clip's on
// a tie. A pure query of the document.

#include <QStringList>
#include <vector>

namespace chaoreo {

class Document;

// Clip indices in document order; `skipped` (if given) gets the names of marked clips left
// out for their skeleton.
std::vector<int> trainingClips(const Document& document, QStringList* skipped = nullptr);

}  // namespace chaoreo
