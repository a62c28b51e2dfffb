#include "render/surface_format.h"

#include <QByteArray>
#include <QtGlobal>

namespace chaoreo {

QSurfaceFormat chaoreoSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  // CHAOREO_SAMPLES overrides the multisampling (0 turns it off) for slow software renderers.
  bool ok = false;
  const int samples = qEnvironmentVariableIntValue("CHAOREO_SAMPLES", &ok);
  // 4× multisampling triples the cost of Mesa's software renderer: off there by default.
  const bool software = qEnvironmentVariableIntValue("LIBGL_ALWAYS_SOFTWARE") == 1 ||
                        qgetenv("GALLIUM_DRIVER") == "llvmpipe";
  format.setSamples(ok ? samples : (software ? 0 : 4));
  return format;
}

}  // namespace chaoreo
