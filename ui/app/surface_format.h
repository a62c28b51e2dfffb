#pragma once
// The OpenGL surface every view of the editor uses: 3.3 core, depth + stencil (the contact
// shadows use the stencil), 4× multisampling for smooth limbs on GPUs (none under
// LIBGL_ALWAYS_SOFTWARE=1; CHAOREO_SAMPLES=N overrides). Call before any widget exists.

namespace chaoreo {

void useEditorSurfaceFormat();

}  // namespace chaoreo
