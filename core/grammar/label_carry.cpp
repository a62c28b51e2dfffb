#include "core/grammar/label_carry.h"

#include <algorithm>
#include <numbers>

namespace chaoreo {

std::vector<LostLabel> carryLabels(const std::string& joint, const Vocabulary& from, Vocabulary& to,
                                   double maxAngleDeg) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  struct Candidate {
    int target;
    double angleDeg;
    const std::string* label;
  };
  std::vector<Candidate> candidates;
  std::vector<LostLabel> lost;
  for (int s = 0; s < from.size(); ++s) {
    const std::string& label = from.label(s);
    if (label.empty()) continue;
    if (to.empty()) {
      lost.push_back({joint, label, 0.0, false});
      continue;
    }
    const Snap snap = to.snap(from.state(s));
    const double angle = snap.angle * kDeg;
    if (angle > maxAngleDeg) {
      lost.push_back({joint, label, angle, false});
    } else {
      candidates.push_back({snap.state, angle, &label});
    }
  }
  // Nearest first, so that when two labels fall on one state the closer one keeps it
  // (stable: equal angles keep the old state order).
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.angleDeg < b.angleDeg; });
  for (const Candidate& c : candidates) {
    if (to.label(c.target).empty()) {
      to.setLabel(c.target, *c.label);
    } else if (to.label(c.target) != *c.label) {
      lost.push_back({joint, *c.label, c.angleDeg, true});
    }
  }
  return lost;
}

}  // namespace chaoreo
