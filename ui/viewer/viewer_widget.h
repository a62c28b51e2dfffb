#pragma once
// The 3D view of the document: draws the shown characters at the current frame with
// chaoreo_render, and navigates like an animation tool. Mouse: left-drag orbits, middle-drag
// or Shift+left-drag pans, wheel zooms, a click picks a joint. Keys (when focused):
// Ctrl+arrows orbit, Ctrl+Shift+arrows pan, +/- zoom, F frames, R follows the dancer (on by
// default); View > Front/Side/Top/Audience (Ctrl+1..4) turn the camera to the standard views.
// The drawing happens in a native OpenGL window inside this widget (ViewerSurface); the
// heads-up text is painted into the same OpenGL frame.

#include <QImage>
#include <QPoint>
#include <QWidget>
#include <glm/vec2.hpp>
#include <memory>
#include <optional>

#include "core/grammar/grammar_model.h"
#include "render/camera_views.h"
#include "render/joint_picking.h"
#include "render/orbit_camera.h"
#include "render/render_scene.h"
#include "ui/document/document.h"
#include "ui/viewer/camera_placement.h"
#include "ui/viewer/view_options.h"

class QPainter;

namespace chaoreo {

class SceneRenderer;
class ViewerSurface;

class ViewerWidget : public QWidget {
  Q_OBJECT

 public:
  explicit ViewerWidget(Document* document, QWidget* parent = nullptr);
  ~ViewerWidget() override;

  const ViewOptions& options() const { return options_; }
  void setOptions(const ViewOptions& options);
  OrbitCamera& camera() { return camera_; }
  // The camera as a project keeps it; restoring it replaces the framing the next paint would
  // do (a project opened shows the dance from where it was saved, not re-framed).
  CameraPlacement cameraPlacement() const;
  void restoreCamera(const CameraPlacement& placement);

  // The trained grammar whose states a picked joint's label shows (null: names only). The
  // clip's joints are matched to the model's by name.
  void setGrammarModel(std::shared_ptr<const GrammarModel> model);
  const std::shared_ptr<const GrammarModel>& grammarModel() const { return model_; }
  // The picked joint's label as drawn ("rForeArm — state 17 of 212 (4.2° from its
  // centroid)"), empty when nothing is picked.
  QString selectionLabel() const;

  // What the last frame drew, for the inspector and for tests that check the drawn posture.
  const RenderScene& lastDrawnScene() const { return lastScene_; }
  int paintCount() const { return paintCount_; }
  JointPick selection() const { return selection_; }
  // The OpenGL renderer string ("llvmpipe (LLVM 15.0.6, 256 bits)"), empty before first paint.
  QString rendererName() const { return rendererName_; }
  // The view as it looks now (3D and heads-up text), drawn again offscreen; null before the
  // view was first shown. Window grabs (screenshots) get the same picture.
  QImage grabFramebuffer();

  QSize sizeHint() const override { return {960, 600}; }

 public slots:
  // Points the camera at the shown characters' current postures, keeping its angles.
  void frameCharacters();
  // Turns the camera to a standard view and frames the dancers in it; following keeps her
  // in the middle of that view.
  void showView(chaoreo::CameraView view);
  void setFollowRoot(bool follow);
  void zoomIn();
  void zoomOut();
  void select(const JointPick& pick);
  // Asks for a new frame (QWidget::update() also does, through paintEvent).
  void redraw();

 signals:
  void optionsChanged(const chaoreo::ViewOptions& options);
  void jointPicked(const chaoreo::JointPick& pick);
  // OpenGL could not be set up (too old a driver); the message says what failed.
  void renderFailed(const QString& message);
  // A frame reached the screen.
  void frameDrawn();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  friend class ViewerSurface;
  void initializeGl();
  void paintGl();
  // The 3D scene and the heads-up text into the bound framebuffer of `size` pixels.
  void drawFrame(const QSize& size, QPaintDevice& hud);
  void releaseGl();
  void paintOverlay(QPainter& painter);
  // Keeps the camera's target over the followed point, at the offset the user panned to.
  void followRoot();
  // Where the camera follows the active character of `scene` over the floor (x, z): its root,
  // steadied over a fraction of a second; none without a character.
  std::optional<glm::vec2> followedPoint(const RenderScene& scene) const;
  // Pans by mouse pixels; while following, the pan moves the dancer's place in the view.
  void panBy(float dx, float dy);
  void pressAt(QMouseEvent* event);
  void dragTo(QMouseEvent* event);
  void releaseAt(QMouseEvent* event);
  void zoomByWheel(QWheelEvent* event);

  Document* document_;
  ViewOptions options_;
  OrbitCamera camera_;
  std::shared_ptr<const GrammarModel> model_;
  ViewerSurface* surface_ = nullptr;  // owned by its window container, a child widget
  std::unique_ptr<SceneRenderer> renderer_;
  RenderScene lastScene_;
  JointPick selection_;
  QString rendererName_;
  QString failure_;
  QImage grabbed_;
  int grabbedAtPaint_ = -1;
  QPoint pressPosition_;
  QPoint lastMouse_;
  bool dragged_ = false;
  bool frameOnNextPaint_ = true;
  glm::vec2 followOffset_{0.0f};  // target minus followed point (x, z), while following
  int paintCount_ = 0;
};

}  // namespace chaoreo
