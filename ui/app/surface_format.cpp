#include "ui/app/surface_format.h"

#include "render/surface_format.h"

namespace chaoreo {

void useEditorSurfaceFormat() {
  QSurfaceFormat::setDefaultFormat(chaoreoSurfaceFormat());
}

}  // namespace chaoreo
