#pragma once
// The active variation as the viewer and timeline show it: the document's derived clip plays
// the variation (with the previewed fills spliced in) and its source clip stands beside it.
// Navigation, not an edit: nothing here goes on the undo stack.

namespace chaoreo {

class Document;

// Creates or updates the derived clip for the active variation and shows it; with no active
// variation, shows the source again if the derived clip was showing.
void showActiveVariation(Document& document);

// The output frame of the active variation whose source frame is nearest `sourceFrame`, or
// -1 when there is no active variation.
int nearestOutputFrame(const Document& document, int sourceFrame);

}  // namespace chaoreo
