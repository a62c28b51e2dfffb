#pragma once
// Turns the document's state at its current frame into the plain RenderScene the renderer
// draws: the active clip (and the compared one), their onion skins and trails. The drawing
// rules live in render/clip_scene.h, shared with the video export.

#include <QColor>

#include "render/clip_scene.h"
#include "render/joint_picking.h"
#include "render/render_scene.h"
#include "ui/document/document.h"
#include "ui/viewer/view_options.h"

namespace chaoreo {

// The colour the dancer of clip `index` gave herself (Inspector), none for the default.
std::optional<glm::vec3> dancerSceneColor(const Document& document, int index);
// The colour clip `index`'s body is drawn in as the `place`th dancer on screen (0 the shown
// clip, 1 the compared one): her own, or the place's default.
QColor dancerColor(const Document& document, int index, int place);

// The shown clips (active first, then the compared one) as render/clip_scene.h wants them;
// views into the document, valid until its clips change.
std::vector<SceneClip> shownSceneClips(const Document& document);
SceneLook sceneLook(const ViewOptions& options);

// An empty scene when the document has no clip. `highlight` marks the picked joint.
RenderScene buildScene(const Document& document, const ViewOptions& options,
                       const JointPick& highlight = {});

// Where each shown character is shifted to (side-by-side layout), in character order.
std::vector<glm::vec3> characterOffsets(const Document& document, const ViewOptions& options);

}  // namespace chaoreo
