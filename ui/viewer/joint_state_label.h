#pragma once
// The text of the label a picked joint gets in the viewer: its name and, once a grammar model
// is loaded, which vocabulary state the joint is in at the shown frame and how far its
// orientation is from that state's centroid ("rForeArm — state 17 of 212 (4.2° from its
// centroid)"). Joints are matched to the model by name, so a model trained on another take
// of the same skeleton applies.

#include <QString>

#include "core/grammar/grammar_model.h"
#include "core/motion/motion.h"

namespace chaoreo {

// `joint` indexes clip.skeleton; `frame` is clamped into the clip. `model` may be null.
QString jointStateLabel(const Clip& clip, int joint, int frame, const GrammarModel* model);

}  // namespace chaoreo
