#include "ui/viewer/viewer_widget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QOpenGLPaintDevice>
#include <QPainter>
#include <QPainterPath>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <cmath>
#include <glm/common.hpp>

#include "render/body_framing.h"
#include "render/clip_scene.h"
#include "render/scene_renderer.h"
#include "ui/viewer/joint_state_label.h"
#include "ui/viewer/scene_builder.h"
#include "ui/viewer/viewer_surface.h"

namespace chaoreo {

ViewerWidget::ViewerWidget(Document* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 200);
  setAttribute(Qt::WA_OpaquePaintEvent);
  surface_ = new ViewerSurface(this);
  QWidget* container = QWidget::createWindowContainer(surface_, this);
  container->setFocusPolicy(Qt::NoFocus);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(container);
  connect(surface_, &QOpenGLWindow::frameSwapped, this, &ViewerWidget::frameDrawn);
  auto repaint = [this] { redraw(); };
  connect(document_, &Document::currentFrameChanged, this, repaint);
  connect(document_, &Document::playRangeChanged, this, repaint);
  connect(document_, &Document::dancerChanged, this, repaint);  // her colour, her caption
  connect(document_, &Document::compareClipChanged, this, [this] {
    frameOnNextPaint_ = true;
    redraw();
  });
  connect(document_, &Document::activeClipChanged, this, [this] {
    selection_ = {};
    frameOnNextPaint_ = true;
    redraw();
  });
}

ViewerWidget::~ViewerWidget() {
  releaseGl();
}

void ViewerWidget::releaseGl() {
  if (!renderer_) return;
  surface_->makeCurrent();
  renderer_.reset();
  surface_->doneCurrent();
}

void ViewerWidget::redraw() {
  surface_->redrawSoon();
}

void ViewerWidget::setOptions(const ViewOptions& options) {
  if (options == options_) return;
  const bool layoutChanged = options.sideBySide != options_.sideBySide;
  // Following starts with the dancer in the middle, wherever the camera had wandered.
  if (options.followRoot && !options_.followRoot) followOffset_ = glm::vec2(0.0f);
  options_ = options;
  if (layoutChanged) frameOnNextPaint_ = true;
  emit optionsChanged(options_);
  redraw();
}

void ViewerWidget::setGrammarModel(std::shared_ptr<const GrammarModel> model) {
  model_ = std::move(model);
  redraw();
}

QString ViewerWidget::selectionLabel() const {
  const int shownClip = selection_.character == 0   ? document_->activeClipIndex()
                        : selection_.character == 1 ? document_->compareClipIndex()
                                                    : -1;
  if (shownClip < 0 || selection_.joint < 0) return {};
  const Clip& clip = *document_->clip(shownClip).clip;
  const int frame = selection_.character == 0
                        ? document_->currentFrame()
                        : frameAtSameTime(clip, document_->currentFrame(), document_->frameTime());
  return jointStateLabel(clip, selection_.joint, frame, model_.get());
}

CameraPlacement ViewerWidget::cameraPlacement() const {
  return {camera_.target(), camera_.yawDegrees(), camera_.pitchDegrees(), camera_.distance(),
          followOffset_};
}

void ViewerWidget::restoreCamera(const CameraPlacement& placement) {
  camera_.setTarget(placement.target);
  camera_.setAngles(placement.yawDegrees, placement.pitchDegrees);
  camera_.setDistance(placement.distance);
  followOffset_ = placement.followOffset;
  frameOnNextPaint_ = false;
  redraw();
}

void ViewerWidget::setFollowRoot(bool follow) {
  ViewOptions options = options_;
  options.followRoot = follow;
  setOptions(options);
}

void ViewerWidget::zoomIn() {
  camera_.zoom(0.85f);
  redraw();
}

void ViewerWidget::zoomOut() {
  camera_.zoom(1.0f / 0.85f);
  redraw();
}

void ViewerWidget::select(const JointPick& pick) {
  selection_ = pick;
  emit jointPicked(pick);
  redraw();
}

void ViewerWidget::frameCharacters() {
  const float aspect = static_cast<float>(width()) / static_cast<float>(std::max(height(), 1));
  const RenderScene scene = buildScene(*document_, options_);
  if (!frameBodies(camera_, scene, aspect)) return;
  // Following keeps this framing: the target's offset from the followed point at this frame.
  if (const auto point = followedPoint(scene)) {
    followOffset_ = glm::vec2(camera_.target().x, camera_.target().z) - *point;
  }
  redraw();
}

void ViewerWidget::showView(CameraView view) {
  const float aspect = static_cast<float>(width()) / static_cast<float>(std::max(height(), 1));
  const RenderScene scene = buildScene(*document_, options_);
  if (!placeCameraView(camera_, view, scene, aspect)) return;
  frameOnNextPaint_ = false;  // the view chosen stays, not the first paint's framing
  // Following from here keeps the dancer where the view put her: in the middle.
  if (const auto point = followedPoint(scene)) {
    followOffset_ = glm::vec2(camera_.target().x, camera_.target().z) - *point;
  }
  redraw();
}

void ViewerWidget::initializeGl() {
  QOpenGLContext* context = surface_->context();
  connect(
      context, &QOpenGLContext::aboutToBeDestroyed, this, [this] { releaseGl(); },
      Qt::DirectConnection);
  const QSurfaceFormat format = context->format();
  rendererName_ = QString::fromLatin1(
      reinterpret_cast<const char*>(context->functions()->glGetString(GL_RENDERER)));
  if (format.majorVersion() * 10 + format.minorVersion() < 33) {
    failure_ = tr("OpenGL 3.3 is needed; this driver offers %1.%2.")
                   .arg(format.majorVersion())
                   .arg(format.minorVersion());
    emit renderFailed(failure_);
    return;
  }
  try {
    renderer_ = std::make_unique<SceneRenderer>();
    renderer_->initialize();
  } catch (const std::exception& error) {
    renderer_.reset();
    failure_ = QString::fromStdString(error.what());
    emit renderFailed(failure_);
  }
}

std::optional<glm::vec2> ViewerWidget::followedPoint(const RenderScene& scene) const {
  if (scene.characters.empty() || scene.characters.front().pose.joints.empty()) return {};
  const glm::vec3& root = scene.characters.front().pose.joints.front();
  glm::vec2 point(root.x, root.z);
  // The root's path averaged over half a second either side, as the video export follows
  // (the hips' sway would shake the whole floor), moved to where the scene draws her.
  const LoadedClip* active = document_->activeClip();
  const int frame = document_->currentFrame();
  if (!active || frame < 0 || frame >= static_cast<int>(active->extent.rootPath.size())) {
    return point;
  }
  const auto& path = active->extent.rootPath;
  const int half = std::max(0, static_cast<int>(std::lround(0.5 / document_->frameTime())));
  const int last = static_cast<int>(path.size()) - 1;
  glm::vec2 sum(0.0f);
  int count = 0;
  for (int f = std::max(frame - half, 0); f <= std::min(frame + half, last); ++f, ++count) {
    sum += glm::vec2(path[static_cast<std::size_t>(f)].x, path[static_cast<std::size_t>(f)].z);
  }
  const glm::vec3& here = path[static_cast<std::size_t>(frame)];
  return point + sum / static_cast<float>(count) - glm::vec2(here.x, here.z);
}

void ViewerWidget::followRoot() {
  if (!options_.followRoot) return;
  const auto point = followedPoint(lastScene_);
  if (!point) return;
  glm::vec3 target = camera_.target();
  target.x = point->x + followOffset_.x;
  target.z = point->y + followOffset_.y;
  camera_.setTarget(target);
}

void ViewerWidget::panBy(float dx, float dy) {
  camera_.pan(dx, dy, height());
  if (!options_.followRoot) return;
  if (const auto point = followedPoint(lastScene_)) {
    followOffset_ = glm::vec2(camera_.target().x, camera_.target().z) - *point;
  }
}

void ViewerWidget::drawFrame(const QSize& size, QPaintDevice& hud) {
  if (frameOnNextPaint_ && document_->activeClip()) {
    frameOnNextPaint_ = false;
    frameCharacters();
  }
  lastScene_ = buildScene(*document_, options_, selection_);
  followRoot();
  if (renderer_) {
    renderer_->render(lastScene_, camera_, glm::ivec2(size.width(), size.height()));
  } else {
    auto* gl = QOpenGLContext::currentContext()->functions();
    gl->glClearColor(0.14f, 0.15f, 0.16f, 1.0f);
    gl->glClear(GL_COLOR_BUFFER_BIT);
  }
  // Text through Qt's OpenGL paint engine, into the same frame: no second pass over the view.
  QPainter painter(&hud);
  paintOverlay(painter);
}

void ViewerWidget::paintGl() {
  const qreal ratio = surface_->devicePixelRatio();
  drawFrame(QSize(qRound(surface_->width() * ratio), qRound(surface_->height() * ratio)),
            *surface_);
  ++paintCount_;
}

QImage ViewerWidget::grabFramebuffer() {
  if (!surface_->isValid()) return {};
  surface_->makeCurrent();
  const qreal ratio = surface_->devicePixelRatio();
  const QSize pixels(qRound(width() * ratio), qRound(height() * ratio));
  QOpenGLFramebufferObjectFormat format;
  format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
  format.setSamples(surface_->format().samples());
  QImage image;
  {
    QOpenGLFramebufferObject framebuffer(pixels, format);
    framebuffer.bind();
    QOpenGLPaintDevice device(pixels);
    device.setDevicePixelRatio(ratio);
    drawFrame(pixels, device);
    image = framebuffer.toImage();
    framebuffer.release();
  }
  surface_->doneCurrent();
  image.setDevicePixelRatio(ratio);
  return image;
}

void ViewerWidget::paintEvent(QPaintEvent*) {
  // On screen the native window covers this widget, so this runs for window grabs (the
  // picture is drawn again offscreen) and when the widget is asked to update.
  redraw();
  const QImage picture = grabFramebuffer();
  QPainter painter(this);
  if (picture.isNull()) {
    painter.fillRect(rect(), QColor(36, 38, 42));
  } else {
    painter.drawImage(rect(), picture);
  }
}

void ViewerWidget::paintOverlay(QPainter& painter) {
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::TextAntialiasing);
  QFont font = this->font();
  painter.setFont(font);
  const LoadedClip* active = document_->activeClip();
  if (!failure_.isEmpty()) {
    painter.setPen(QColor(240, 120, 110));
    painter.drawText(rect().adjusted(24, 24, -24, -24), Qt::AlignCenter | Qt::TextWordWrap,
                     tr("The 3D view cannot draw: %1").arg(failure_));
    return;
  }
  if (!active) {
    font.setPointSizeF(font.pointSizeF() * 1.25);
    painter.setFont(font);
    painter.setPen(QColor(170, 174, 182));
    painter.drawText(rect(), Qt::AlignCenter,
                     tr("Drop BVH motion files here\nor open them with File ▸ Open (Ctrl+O)"));
    return;
  }
  // Heads-up display: what is shown and when, in the corner where animators look for it.
  const double seconds = document_->currentFrame() * document_->frameTime();
  // The take's name, and who dances it when the dancer was named (Inspector).
  const QString clipName = QString::fromStdString(active->clip->name);
  const QString dancer = document_->dancerName(document_->activeClipIndex());
  const QString title = dancer == clipName ? clipName : tr("%1 · %2").arg(dancer, clipName);
  QString line = tr("Frame %1 / %2   ·   %3 s")
                     .arg(document_->currentFrame())
                     .arg(std::max(document_->frameCount() - 1, 0))
                     .arg(seconds, 0, 'f', 2);
  QFont titleFont = font;
  titleFont.setPointSizeF(font.pointSizeF() * 1.2);
  titleFont.setBold(true);
  painter.setFont(titleFont);
  painter.setPen(QColor(232, 234, 238));
  painter.drawText(QPoint(16, 16 + QFontMetrics(titleFont).ascent()), title);
  painter.setFont(font);
  painter.setPen(QColor(168, 172, 180));
  const int lineY = 22 + QFontMetrics(titleFont).height() + QFontMetrics(font).ascent();
  painter.drawText(QPoint(16, lineY), line);
  if (document_->compareClipIndex() >= 0) {
    // The partner on a line of its own, in its dancer's colour: "beside" only when she stands
    // beside; otherwise the two share the floor.
    const int partner = document_->compareClipIndex();
    const QString take = QString::fromStdString(document_->clip(partner).clip->name);
    const QString dancerName = document_->dancerName(partner);
    const QString name = dancerName == take ? take : tr("%1 (%2)").arg(dancerName, take);
    painter.setPen(dancerColor(*document_, partner, 1));
    painter.drawText(QPoint(16, lineY + QFontMetrics(font).lineSpacing()),
                     options_.sideBySide ? tr("beside: %1").arg(name) : tr("with: %1").arg(name));
  }
  if (options_.onionSkins) {
    painter.setPen(QColor(140, 170, 230));
    painter.drawText(QPoint(16, height() - 16),
                     tr("Onion skins: %1 before (blue), %1 after (green), every %2 frames")
                         .arg(options_.onionCount)
                         .arg(options_.onionStep));
  }

  // The picked joint's name, on a label beside it.
  if (selection_.character >= 0 &&
      selection_.character < static_cast<int>(lastScene_.characters.size())) {
    const auto& joints =
        lastScene_.characters[static_cast<std::size_t>(selection_.character)].pose.joints;
    const int shownClip =
        selection_.character == 0 ? document_->activeClipIndex() : document_->compareClipIndex();
    if (selection_.joint >= 0 && selection_.joint < static_cast<int>(joints.size()) &&
        shownClip >= 0) {
      const glm::vec3 at =
          camera_.project(joints[static_cast<std::size_t>(selection_.joint)], {width(), height()});
      const QString name = selectionLabel();
      const QFontMetrics metrics(font);
      QRectF box(at.x + 14, at.y - metrics.height() - 8, metrics.horizontalAdvance(name) + 16,
                 metrics.height() + 8);
      // Long labels (a model's state) stay inside the view.
      if (box.right() > width() - 8) box.moveRight(std::max(width() - 8.0, box.width() + 8.0));
      QPainterPath path;
      path.addRoundedRect(box, 4, 4);
      painter.fillPath(path, QColor(20, 22, 26, 220));
      painter.setPen(QColor(255, 220, 90));
      painter.drawLine(QPointF(at.x + 4, at.y - 4), box.bottomLeft() + QPointF(0, -4));
      painter.drawText(box, Qt::AlignCenter, name);
    }
  }
}

void ViewerWidget::mousePressEvent(QMouseEvent* event) {
  pressAt(event);
}
void ViewerWidget::mouseMoveEvent(QMouseEvent* event) {
  dragTo(event);
}
void ViewerWidget::mouseReleaseEvent(QMouseEvent* event) {
  releaseAt(event);
}
void ViewerWidget::wheelEvent(QWheelEvent* event) {
  zoomByWheel(event);
}

void ViewerWidget::pressAt(QMouseEvent* event) {
  pressPosition_ = lastMouse_ = event->position().toPoint();
  dragged_ = false;
  setFocus(Qt::MouseFocusReason);
}

void ViewerWidget::dragTo(QMouseEvent* event) {
  const QPoint position = event->position().toPoint();
  const QPoint delta = position - lastMouse_;
  lastMouse_ = position;
  if ((position - pressPosition_).manhattanLength() > 3) dragged_ = true;
  const bool pan =
      (event->buttons() & Qt::MiddleButton) ||
      ((event->buttons() & Qt::LeftButton) && (event->modifiers() & Qt::ShiftModifier));
  if (pan) {
    panBy(static_cast<float>(delta.x()), static_cast<float>(delta.y()));
  } else if (event->buttons() & Qt::LeftButton) {
    camera_.orbit(-0.4f * static_cast<float>(delta.x()), 0.3f * static_cast<float>(delta.y()));
  } else if (event->buttons() & Qt::RightButton) {
    camera_.zoom(std::pow(1.01f, static_cast<float>(delta.y())));
  } else {
    return;
  }
  redraw();
}

void ViewerWidget::releaseAt(QMouseEvent* event) {
  if (dragged_ || event->button() != Qt::LeftButton) return;
  const Ray ray = camera_.rayThrough(glm::vec2(event->position().x(), event->position().y()),
                                     glm::ivec2(width(), height()));
  select(pickJoint(lastScene_, ray));
}

void ViewerWidget::zoomByWheel(QWheelEvent* event) {
  const float notches = static_cast<float>(event->angleDelta().y()) / 120.0f;
  camera_.zoom(std::pow(0.88f, notches));
  redraw();
}

void ViewerWidget::keyPressEvent(QKeyEvent* event) {
  const bool ctrl = event->modifiers() & Qt::ControlModifier;
  const bool shift = event->modifiers() & Qt::ShiftModifier;
  const float step = 10.0f;
  const float panStep = static_cast<float>(height()) * 0.05f;
  switch (event->key()) {
    case Qt::Key_Left:
    case Qt::Key_Right:
    case Qt::Key_Up:
    case Qt::Key_Down: {
      if (!ctrl) return QWidget::keyPressEvent(event);
      const float x = event->key() == Qt::Key_Left    ? -1.0f
                      : event->key() == Qt::Key_Right ? 1.0f
                                                      : 0.0f;
      const float y = event->key() == Qt::Key_Up     ? -1.0f
                      : event->key() == Qt::Key_Down ? 1.0f
                                                     : 0.0f;
      if (shift) {
        panBy(-x * panStep, -y * panStep);
      } else {
        camera_.orbit(x * step, -y * step);
      }
      break;
    }
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      camera_.zoom(0.85f);
      break;
    case Qt::Key_Minus:
      camera_.zoom(1.0f / 0.85f);
      break;
    default:
      return QWidget::keyPressEvent(event);
  }
  redraw();
}

}  // namespace chaoreo
