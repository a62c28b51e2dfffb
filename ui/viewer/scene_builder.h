#pragma once
// Turns the document's state at its current frame into the plain RenderScene the renderer
// draws: the active clip (and the compared one), their onion skins and trails.

#include "render/joint_picking.h"
#include "render/render_scene.h"
#include "ui/document/document.h"
#include "ui/viewer/view_options.h"

namespace chaoreo {

// Colours of the characters, in order: the active clip, then the compared one.
glm::vec3 characterColor(int character);

// Frame of `clip` at the same time as `frame` of a clip with `frameTime` seconds per frame.
int frameAtSameTime(const Clip& clip, int frame, double frameTime);

// An empty scene when the document has no clip. `highlight` marks the picked joint.
RenderScene buildScene(const Document& document, const ViewOptions& options,
                       const JointPick& highlight = {});

// Where each shown character is shifted to (side-by-side layout), in character order.
std::vector<glm::vec3> characterOffsets(const Document& document, const ViewOptions& options);

}  // namespace chaoreo
