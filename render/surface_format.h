#pragma once
// The OpenGL surface format the editor's views and the offscreen video export share:
// 3.3 core, depth + stencil (the contact shadows use the stencil), 4× multisampling on
// GPUs (none under LIBGL_ALWAYS_SOFTWARE=1 or GALLIUM_DRIVER=llvmpipe; CHAOREO_SAMPLES=N
// overrides). Sharing it is what makes a video frame the same picture as the viewer's.

#include <QSurfaceFormat>

namespace chaoreo {

QSurfaceFormat chaoreoSurfaceFormat();

}  // namespace chaoreo
