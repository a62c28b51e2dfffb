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
  redrawWanted_ = true;
  update();
  if (redrawPosted_) return;
  redrawPosted_ = true;
  // A posted UpdateRequest paints at once, without waiting for the platform's update timer.
  QCoreApplication::postEvent(this, new QEvent(QEvent::UpdateRequest), Qt::LowEventPriority);
}

bool ViewerSurface::event(QEvent* event) {
  if (event->type() == QEvent::UpdateRequest) {
    redrawPosted_ = false;
    // Qt 6.4 paints on every UpdateRequest, dirty or not, so the request update() scheduled
    // would draw the same frame a second time after the posted one: that doubled the cost
    // of every frame. A request that arrives when nothing changed since the last paint is
    // dropped.
    if (!redrawWanted_) return true;
  }
  return QOpenGLWindow::event(event);
}

void ViewerSurface::initializeGL() {
  viewer_->initializeGl();
}

void ViewerSurface::paintGL() {
  redrawWanted_ = false;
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
