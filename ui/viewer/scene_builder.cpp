#include "ui/viewer/scene_builder.h"

#include <algorithm>

namespace chaoreo {

std::optional<glm::vec3> dancerSceneColor(const Document& document, int index) {
  if (index < 0 || index >= document.clipCount()) return std::nullopt;
  const auto rgb = dancerRgb(document.dancer(index).color);
  if (!rgb) return std::nullopt;
  return glm::vec3((*rgb)[0], (*rgb)[1], (*rgb)[2]);
}

QColor dancerColor(const Document& document, int index, int place) {
  const glm::vec3 c = dancerSceneColor(document, index).value_or(characterColor(place));
  return QColor::fromRgbF(c.r, c.g, c.b);
}

std::vector<SceneClip> shownSceneClips(const Document& document) {
  std::vector<SceneClip> clips;
  for (int index : {document.activeClipIndex(), document.compareClipIndex()}) {
    if (index < 0) continue;
    const LoadedClip& loaded = document.clip(index);
    SceneClip shown{loaded.clip.get(), &loaded.extent};
    shown.color = dancerSceneColor(document, index);
    if (clips.empty()) {
      // The active clip's trail covers the play range; the compared one's its whole take.
      shown.trailBegin = document.playRange().in;
      shown.trailEnd = document.playRange().out;
    }
    clips.push_back(shown);
  }
  return clips;
}

SceneLook sceneLook(const ViewOptions& options) {
  SceneLook look;
  look.onionSkins = options.onionSkins;
  look.onionCount = options.onionCount;
  look.onionStep = options.onionStep;
  look.showTrail = options.showTrail;
  look.sideBySide = options.sideBySide;
  look.showGrid = options.showGrid;
  look.showShadows = options.showShadows;
  return look;
}

std::vector<glm::vec3> characterOffsets(const Document& document, const ViewOptions& options) {
  return clipOffsets(shownSceneClips(document), options.sideBySide);
}

RenderScene buildScene(const Document& document, const ViewOptions& options,
                       const JointPick& highlight) {
  return buildClipScene(shownSceneClips(document), document.currentFrame(), document.frameTime(),
                        sceneLook(options), highlight.character, highlight.joint);
}

}  // namespace chaoreo
