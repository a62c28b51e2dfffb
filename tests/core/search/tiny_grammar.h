#pragma once
// Hand-made grammars for search tests: a chain skeleton whose joints rotate about z, one
// vocabulary state per 20 degrees, graphs and influence tables counted from given sequences.

#include <vector>

#include "core/grammar/grammar_model.h"

namespace chaoreo::testing {

// sequences[j] = the state sequences (one per "clip") of joint j; every joint needs the same
// number of clips of equal lengths per clip (the influence tables pair frames up).
// stateCounts[j] = vocabulary size of joint j. Joint j's state s is a rotation of 20 s degrees
// about z. Joint 0 is the root, joint j > 0 hangs from joint j - 1.
GrammarModel makeTinyGrammar(const std::vector<int>& stateCounts,
                             const std::vector<std::vector<std::vector<int>>>& sequences,
                             const TransitionPolicy& policy = {});

}  // namespace chaoreo::testing
