#pragma once
// Carrying a dancer's state labels onto a newly learned vocabulary. Retraining learns the
// states afresh, so their indices (and, when the corpus or the options changed, their
// orientations) change; the labels name orientations ("passe", "arms open"), so each goes to
// the new state nearest the orientation it labelled. A label is lost, and said so, when no new
// state lies within `maxAngleDeg` of its orientation or when a nearer label already took that
// state (two old states merged into one new one).

#include <string>
#include <vector>

#include "core/grammar/vocabulary.h"

namespace chaoreo {

struct LostLabel {
  std::string joint;
  std::string label;
  double angleDeg = 0;  // from the labelled orientation to the nearest new state
  bool taken = false;   // the nearest state went to a nearer label
};

// Labels the states of `to` after the labelled states of `from` (a vocabulary of `joint`);
// returns the labels that could not be carried. A state of `to` that already has a label keeps
// it. Unlabelled states of `from` are ignored.
std::vector<LostLabel> carryLabels(const std::string& joint, const Vocabulary& from, Vocabulary& to,
                                   double maxAngleDeg);

}  // namespace chaoreo
