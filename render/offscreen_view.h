#pragma once
// Draws RenderScenes into an offscreen framebuffer with its own OpenGL context and reads
// the pixels back: the frames of an exported video. Needs a QGuiApplication; create, use
// and destroy it on the GUI thread (Qt creates offscreen surfaces there). Under a display
// without a GPU it runs on Mesa's llvmpipe like the editor (xvfb-run, LIBGL_ALWAYS_SOFTWARE=1).

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QSize>
#include <QString>
#include <cstdint>
#include <memory>
#include <vector>

#include "render/orbit_camera.h"
#include "render/render_scene.h"

namespace chaoreo {

class SceneRenderer;

class OffscreenView {
 public:
  // Throws std::runtime_error saying what failed (no OpenGL 3.3, a shader that does not build).
  explicit OffscreenView(const QSize& size);
  ~OffscreenView();
  OffscreenView(const OffscreenView&) = delete;
  OffscreenView& operator=(const OffscreenView&) = delete;

  // Draws the scene and reads it back into `rgba` (width * height * 4 bytes, resized if
  // needed), last row first as OpenGL gives it.
  void render(const RenderScene& scene, const OrbitCamera& camera, std::vector<std::uint8_t>& rgba);

  QSize size() const { return size_; }
  QString rendererName() const { return rendererName_; }

 private:
  QSize size_;
  QOffscreenSurface surface_;
  QOpenGLContext context_;
  std::unique_ptr<QOpenGLFramebufferObject> framebuffer_;  // multisampled when the format is
  std::unique_ptr<QOpenGLFramebufferObject> resolved_;     // single-sampled copy to read
  std::unique_ptr<SceneRenderer> renderer_;
  QString rendererName_;
};

}  // namespace chaoreo
