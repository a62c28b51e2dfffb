#include "ui/viewer/viewer_surface.h"

#include <QCoreApplication>
#include <QMouseEvent>
#include <QWheelEvent>

#include "ui/viewer/viewer_widget.h"

namespace chaoreo {

ViewerSurface::ViewerSurface(ViewerWidget* viewer)
    : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate), viewer_(viewer) {
  setFlag(Qt::WindowDoesNotAcceptFocus);
}

void ViewerSurface::redrawSoon() {
  update();
  if (redrawPosted_) return;
  redrawPosted_ = true;
  // A posted UpdateRequest paints the dirty window at once; the one update() scheduled
  // finds nothing left to paint.
  QCoreApplication::postEvent(this, new QEvent(QEvent::UpdateRequest), Qt::LowEventPriority);
}

bool ViewerSurface::event(QEvent* event) {
  if (event->type() == QEvent::UpdateRequest) redrawPosted_ = false;
  return QOpenGLWindow::event(event);
}

void ViewerSurface::initializeGL() {
  viewer_->initializeGl();
}

void ViewerSurface::paintGL() {
  viewer_->paintGl();
}

void ViewerSurface::mousePressEvent(QMouseEvent* event) {
  viewer_->pressAt(event);
}

void ViewerSurface::mouseMoveEvent(QMouseEvent* event) {
  viewer_->dragTo(event);
}

void ViewerSurface::mouseReleaseEvent(QMouseEvent* event) {
  viewer_->releaseAt(event);
}

void ViewerSurface::wheelEvent(QWheelEvent* event) {
  viewer_->zoomByWheel(event);
}

}  // namespace chaoreo
