#include "render/offscreen_view.h"

#include <QOpenGLExtraFunctions>
#include <stdexcept>

#include "render/scene_renderer.h"
#include "render/surface_format.h"

namespace chaoreo {

OffscreenView::OffscreenView(const QSize& size) : size_(size) {
  const QSurfaceFormat format = chaoreoSurfaceFormat();
  surface_.setFormat(format);
  surface_.create();
  context_.setFormat(format);
  if (!context_.create() || !surface_.isValid() || !context_.makeCurrent(&surface_)) {
    throw std::runtime_error(
        "cannot create an offscreen OpenGL context (is there a display? "
        "run under xvfb-run on a machine without one)");
  }
  const QSurfaceFormat got = context_.format();
  if (got.majorVersion() * 10 + got.minorVersion() < 33) {
    context_.doneCurrent();
    throw std::runtime_error("OpenGL 3.3 is needed; this driver offers " +
                             std::to_string(got.majorVersion()) + "." +
                             std::to_string(got.minorVersion()));
  }
  rendererName_ = QString::fromLatin1(
      reinterpret_cast<const char*>(context_.functions()->glGetString(GL_RENDERER)));
  QOpenGLFramebufferObjectFormat fboFormat;
  fboFormat.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
  fboFormat.setSamples(format.samples());
  framebuffer_ = std::make_unique<QOpenGLFramebufferObject>(size, fboFormat);
  if (format.samples() > 0) resolved_ = std::make_unique<QOpenGLFramebufferObject>(size);
  renderer_ = std::make_unique<SceneRenderer>();
  try {
    framebuffer_->bind();
    renderer_->initialize();
  } catch (...) {
    renderer_.reset();
    resolved_.reset();
    framebuffer_.reset();
    context_.doneCurrent();
    throw;
  }
}

OffscreenView::~OffscreenView() {
  // The renderer's buffers and the framebuffers belong to the context: free them in it.
  context_.makeCurrent(&surface_);
  renderer_.reset();
  resolved_.reset();
  framebuffer_.reset();
  context_.doneCurrent();
}

void OffscreenView::render(const RenderScene& scene, const OrbitCamera& camera,
                           std::vector<std::uint8_t>& rgba) {
  context_.makeCurrent(&surface_);
  framebuffer_->bind();
  renderer_->render(scene, camera, glm::ivec2(size_.width(), size_.height()));
  QOpenGLFramebufferObject* source = framebuffer_.get();
  if (resolved_) {
    QOpenGLFramebufferObject::blitFramebuffer(resolved_.get(), framebuffer_.get());
    source = resolved_.get();
  }
  rgba.resize(static_cast<std::size_t>(size_.width()) * size_.height() * 4);
  QOpenGLExtraFunctions* gl = context_.extraFunctions();
  gl->glBindFramebuffer(GL_READ_FRAMEBUFFER, source->handle());
  gl->glPixelStorei(GL_PACK_ALIGNMENT, 4);
  gl->glReadPixels(0, 0, size_.width(), size_.height(), GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  gl->glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_->handle());
}

}  // namespace chaoreo
