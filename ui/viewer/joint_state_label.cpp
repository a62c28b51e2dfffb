#include "ui/viewer/joint_state_label.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

namespace chaoreo {

QString jointStateLabel(const Clip& clip, int joint, int frame, const GrammarModel* model) {
  const auto& joints = clip.skeleton.joints;
  if (joint < 0 || joint >= static_cast<int>(joints.size())) return {};
  const std::string& name = joints[static_cast<std::size_t>(joint)].name;
  const QString shownName = QString::fromStdString(name);
  if (!model) return shownName;
  auto tr = [](const char* text) { return QCoreApplication::translate("JointStateLabel", text); };
  const auto modelJoint = model->skeleton().findJoint(name);
  if (!modelJoint) return tr("%1 — not in the model's skeleton").arg(shownName);
  if (!model->isModelled(*modelJoint)) return tr("%1 — not modelled").arg(shownName);
  if (clip.motion.frameCount() == 0) return shownName;
  const int shownFrame = std::clamp(frame, 0, clip.motion.frameCount() - 1);
  const Snap snap = model->vocabulary(*modelJoint).snap(clip.motion.rotation(joint, shownFrame));
  const double degrees = snap.angle * 180.0 / M_PI;
  return tr("%1 — state %2 of %3 (%4° from its centroid)")
      .arg(shownName)
      .arg(snap.state)
      .arg(model->stateCount(*modelJoint))
      .arg(degrees, 0, 'f', 1);
}

}  // namespace chaoreo
