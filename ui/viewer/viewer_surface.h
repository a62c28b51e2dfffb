#pragma once
// The native OpenGL window inside the viewer (through QWidget::createWindowContainer): it
// draws for its ViewerWidget and hands mouse input back to it. A native window swaps its own
// pixels to the screen; a QOpenGLWidget would make Qt compose the whole main window with
// OpenGL on every frame, which under Mesa's llvmpipe costs several times the 3D view itself.
// It never takes keyboard focus, so shortcuts and keys keep going to the widgets.

#include <QOpenGLWindow>

namespace chaoreo {

class ViewerWidget;

class ViewerSurface : public QOpenGLWindow {
  Q_OBJECT

 public:
  explicit ViewerSurface(ViewerWidget* viewer);

  // Draws as soon as the event loop runs again (QWindow::requestUpdate waits up to 5 ms).
  void redrawSoon();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  bool event(QEvent* event) override;

 private:
  ViewerWidget* viewer_;
  bool redrawPosted_ = false;
  bool redrawWanted_ = false;  // cleared by each paint: a later UpdateRequest has nothing new
};

}  // namespace chaoreo
