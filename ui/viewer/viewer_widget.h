#pragma once
// The 3D view of the document: draws the shown characters at the current frame with
// chaoreo_render, and navigates like an animation tool. Mouse: left-drag orbits, middle-drag
// or Shift+left-drag pans, wheel zooms, a click picks a joint. Keys (when focused):
// Ctrl+arrows orbit, Ctrl+Shift+arrows pan, +/- zoom, F frames, R follows the root.

#include <QOpenGLWidget>
#include <QPainter>
#include <QPoint>
#include <memory>

#include "render/joint_picking.h"
#include "render/orbit_camera.h"
#include "render/render_scene.h"
#include "ui/document/editor_document.h"
#include "ui/viewer/view_options.h"

namespace chaoreo {

class SceneRenderer;
class ViewerOverlay;

class ViewerWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit ViewerWidget(EditorDocument* document, QWidget* parent = nullptr);
  ~ViewerWidget() override;

  const ViewOptions& options() const { return options_; }
  void setOptions(const ViewOptions& options);
  OrbitCamera& camera() { return camera_; }

  // What the last paintGL drew, for the inspector and for tests that check the drawn posture.
  const RenderScene& lastDrawnScene() const { return lastScene_; }
  int paintCount() const { return paintCount_; }
  JointPick selection() const { return selection_; }
  // The OpenGL renderer string ("llvmpipe (LLVM 15.0.6, 256 bits)"), empty before first paint.
  QString rendererName() const { return rendererName_; }

  QSize sizeHint() const override { return {960, 600}; }

 public slots:
  // Points the camera at the shown characters' current postures, keeping its angles.
  void frameCharacters();
  void setFollowRoot(bool follow);
  void zoomIn();
  void zoomOut();
  void select(const JointPick& pick);

 signals:
  void optionsChanged(const chaoreo::ViewOptions& options);
  void jointPicked(const chaoreo::JointPick& pick);
  // OpenGL could not be set up (too old a driver); the message says what failed.
  void renderFailed(const QString& message);

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  friend class ViewerOverlay;
  void releaseGl();
  // The heads-up text and joint label, painted by a transparent child widget on top of the
  // OpenGL picture (window grabs and every platform compose child widgets reliably).
  void paintOverlay(QPainter& painter);
  void followRoot();

  EditorDocument* document_;
  ViewOptions options_;
  OrbitCamera camera_;
  std::unique_ptr<SceneRenderer> renderer_;
  QWidget* overlay_ = nullptr;
  RenderScene lastScene_;
  JointPick selection_;
  QString rendererName_;
  QString failure_;
  QPoint pressPosition_;
  QPoint lastMouse_;
  bool dragged_ = false;
  bool frameOnNextPaint_ = true;
  int paintCount_ = 0;
};

}  // namespace chaoreo
