#include "render/scene_renderer.h"

#include <QFile>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/quaternion.hpp>
#include <stdexcept>

namespace chaoreo {
namespace {

// Colours of the set: a neutral grey stage so that the characters' colours carry meaning.
constexpr glm::vec3 kShadowLightDirection(0.25f, 1.0f, 0.18f);  // towards the light
constexpr float kShadowAlpha = 0.42f;

// Attribute locations shared with resources/shaders/solid.vert.
enum Attribute : GLuint {
  kPosition = 0,
  kNormal = 1,
  kTranslation = 2,
  kRotation = 3,
  kScale = 4,
  kColor = 5
};

// Attribute locations shared with resources/shaders/capsule.vert.
enum CapsuleAttribute : GLuint {
  kCorner = 0,
  kCapsuleFrom = 1,
  kCapsuleTo = 2,
  kCapsuleShape = 3,
  kCapsuleColor = 4
};

QString shaderSource(const QString& name) {
  QFile file(QStringLiteral(":/shaders/") + name);
  if (!file.open(QIODevice::ReadOnly)) {
    throw std::runtime_error("missing shader resource :/shaders/" + name.toStdString());
  }
  return QString::fromUtf8(file.readAll());
}

std::unique_ptr<QOpenGLShaderProgram> buildProgram(const QString& vertex, const QString& fragment) {
  auto program = std::make_unique<QOpenGLShaderProgram>();
  if (!program->addShaderFromSourceCode(QOpenGLShader::Vertex, shaderSource(vertex)) ||
      !program->addShaderFromSourceCode(QOpenGLShader::Fragment, shaderSource(fragment)) ||
      !program->link()) {
    throw std::runtime_error("shader " + vertex.toStdString() + "/" + fragment.toStdString() +
                             " does not build: " + program->log().toStdString());
  }
  return program;
}

}  // namespace

SceneRenderer::SceneRenderer() = default;

SceneRenderer::~SceneRenderer() {
  if (!initialized_) return;
  for (Mesh* mesh : {&sphere_, &spindle_}) {
    mesh->vao.destroy();
    mesh->vertices.destroy();
    mesh->indices.destroy();
  }
  groundVao_.destroy();
  groundCorners_.destroy();
  instanceBuffer_.destroy();
  capsuleVao_.destroy();
  capsuleCorners_.destroy();
  capsuleBuffer_.destroy();
}

void SceneRenderer::initialize() {
  initializeOpenGLFunctions();
  solid_ = buildProgram("solid.vert", "solid.frag");
  ground_ = buildProgram("ground.vert", "ground.frag");
  capsule_ = buildProgram("capsule.vert", "capsule.frag");
  backdrop_ = buildProgram("backdrop.vert", "backdrop.frag");

  instanceBuffer_.create();
  instanceBuffer_.setUsagePattern(QOpenGLBuffer::StreamDraw);
  // Few vertices: Mesa's llvmpipe shades vertices on one thread, so the vertex count, not the
  // pixel count, decides whether software rendering keeps 60 frames per second.
  uploadMesh(sphere_, makeSphere(10, 6));
  uploadMesh(spindle_, makeBoneSpindle(9));

  capsuleBuffer_.create();
  capsuleBuffer_.setUsagePattern(QOpenGLBuffer::StreamDraw);
  capsuleVao_.create();
  capsuleVao_.bind();
  const float quad[] = {0, -1, 1, -1, 0, 1, 1, 1};  // a triangle strip
  capsuleCorners_.create();
  capsuleCorners_.bind();
  capsuleCorners_.allocate(quad, sizeof(quad));
  glEnableVertexAttribArray(kCorner);
  glVertexAttribPointer(kCorner, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  for (GLuint a : {kCapsuleFrom, kCapsuleTo, kCapsuleShape, kCapsuleColor}) {
    glEnableVertexAttribArray(a);
    glVertexAttribDivisor(a, 1);
  }
  capsuleVao_.release();

  groundVao_.create();
  groundVao_.bind();
  const float corners[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  groundCorners_.create();
  groundCorners_.bind();
  groundCorners_.allocate(corners, sizeof(corners));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  groundVao_.release();
  initialized_ = true;
}

void SceneRenderer::uploadMesh(Mesh& mesh, const PrimitiveMesh& data) {
  mesh.vao.create();
  mesh.vao.bind();
  mesh.vertices.create();
  mesh.vertices.bind();
  mesh.vertices.allocate(data.vertices.data(),
                         static_cast<int>(data.vertices.size() * sizeof(MeshVertex)));
  glEnableVertexAttribArray(kPosition);
  glVertexAttribPointer(kPosition, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<const void*>(offsetof(MeshVertex, position)));
  glEnableVertexAttribArray(kNormal);
  glVertexAttribPointer(kNormal, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<const void*>(offsetof(MeshVertex, normal)));
  mesh.indices.create();
  mesh.indices.bind();
  mesh.indices.allocate(data.indices.data(),
                        static_cast<int>(data.indices.size() * sizeof(std::uint16_t)));
  mesh.indexCount = static_cast<int>(data.indices.size());
  for (GLuint a : {kTranslation, kRotation, kScale, kColor}) {
    glEnableVertexAttribArray(a);
    glVertexAttribDivisor(a, 1);
  }
  mesh.vao.release();
}

void SceneRenderer::drawInstances(Mesh& mesh, int first, int count) {
  if (count <= 0) return;
  mesh.vao.bind();
  instanceBuffer_.bind();
  // GL 3.3 has no base-instance draw, so point the per-instance attributes at the range.
  const std::size_t base = static_cast<std::size_t>(first) * sizeof(SolidInstance);
  auto pointer = [&](GLuint attribute, int size, std::size_t offset) {
    glVertexAttribPointer(attribute, size, GL_FLOAT, GL_FALSE, sizeof(SolidInstance),
                          reinterpret_cast<const void*>(base + offset));
  };
  pointer(kTranslation, 3, offsetof(SolidInstance, translation));
  pointer(kRotation, 4, offsetof(SolidInstance, rotation));
  pointer(kScale, 3, offsetof(SolidInstance, scale));
  pointer(kColor, 4, offsetof(SolidInstance, color));
  glDrawElementsInstanced(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_SHORT, nullptr, count);
  mesh.vao.release();
  ++stats_.drawCalls;
  stats_.triangles += mesh.indexCount / 3 * count;
}

void SceneRenderer::drawCapsules(int first, int count) {
  if (count <= 0) return;
  capsuleVao_.bind();
  capsuleBuffer_.bind();
  const std::size_t base = static_cast<std::size_t>(first) * sizeof(CapsuleInstance);
  auto pointer = [&](GLuint attribute, int size, std::size_t offset) {
    glVertexAttribPointer(attribute, size, GL_FLOAT, GL_FALSE, sizeof(CapsuleInstance),
                          reinterpret_cast<const void*>(base + offset));
  };
  pointer(kCapsuleFrom, 3, offsetof(CapsuleInstance, from));
  pointer(kCapsuleTo, 3, offsetof(CapsuleInstance, to));
  pointer(kCapsuleShape, 3, offsetof(CapsuleInstance, shape));
  pointer(kCapsuleColor, 4, offsetof(CapsuleInstance, color));
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, count);
  capsuleVao_.release();
  ++stats_.drawCalls;
  stats_.triangles += 2 * count;
}

void SceneRenderer::drawBackground() {
  // One shaded triangle, not a full-screen pass with per-pixel maths nor a stack of scissored
  // clears (each of which Mesa turns into a draw of its own).
  backdrop_->bind();
  glUniform3f(backdrop_->uniformLocation("uBottom"), 0.105f, 0.11f, 0.12f);
  glUniform3f(backdrop_->uniformLocation("uTop"), 0.26f, 0.27f, 0.29f);
  groundVao_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  groundVao_.release();
  ++stats_.drawCalls;
  ++stats_.triangles;
}

void SceneRenderer::drawGround(const RenderScene& scene, const glm::mat4& viewProjection) {
  const float step = niceGridStep(scene.bodyHeight);
  ground_->bind();
  glUniformMatrix4fv(ground_->uniformLocation("uViewProjection"), 1, GL_FALSE,
                     glm::value_ptr(viewProjection));
  glUniform3fv(ground_->uniformLocation("uCenter"), 1, glm::value_ptr(scene.focus));
  glUniform1f(ground_->uniformLocation("uFloor"), scene.floorHeight);
  glUniform1f(ground_->uniformLocation("uStep"), step);
  // The square ends where the grid has faded out: pixels beyond would cost shading for nothing.
  const float fadeRadius = std::max(scene.bodyHeight * 5.0f, step * 12.0f);
  glUniform1f(ground_->uniformLocation("uHalfSize"), fadeRadius);
  glUniform1f(ground_->uniformLocation("uFadeRadius"), fadeRadius);
  groundVao_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 6);
  groundVao_.release();
  ++stats_.drawCalls;
  stats_.triangles += 2;
}

void SceneRenderer::render(const RenderScene& scene, const OrbitCamera& camera,
                           const glm::ivec2& viewport) {
  stats_ = {};
  buildBatches(scene, batches_);
  const RenderBatches& batches = batches_;
  stats_.instances = batches.instanceCount();

  // Qt's paint engine may draw text into the same frame: start from a known state.
  glViewport(0, 0, viewport.x, viewport.y);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilMask(0xFF);
  glClearStencil(0);
  glClearDepthf(1.0f);
  glDepthMask(GL_TRUE);
  glClearColor(0.105f, 0.11f, 0.12f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  drawBackground();

  const float aspect = static_cast<float>(viewport.x) / static_cast<float>(std::max(viewport.y, 1));
  const glm::mat4 viewProjection = camera.projection(aspect) * camera.view();
  const glm::vec3 eye = camera.eye();
  const glm::vec3 lightDirection = glm::normalize(kShadowLightDirection);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  if (scene.showGrid) drawGround(scene, viewProjection);

  instanceBuffer_.bind();
  instanceBuffer_.allocate(batches.solids.data(),
                           static_cast<int>(batches.solids.size() * sizeof(SolidInstance)));
  capsuleBuffer_.bind();
  capsuleBuffer_.allocate(batches.capsules.data(),
                          static_cast<int>(batches.capsules.size() * sizeof(CapsuleInstance)));

  capsule_->bind();
  glUniformMatrix4fv(capsule_->uniformLocation("uViewProjection"), 1, GL_FALSE,
                     glm::value_ptr(viewProjection));
  glUniform3fv(capsule_->uniformLocation("uEye"), 1, glm::value_ptr(eye));
  glUniform3fv(capsule_->uniformLocation("uLightDir"), 1, glm::value_ptr(lightDirection));
  glUniform1f(capsule_->uniformLocation("uFloor"), scene.floorHeight);
  glUniform1f(capsule_->uniformLocation("uShadowAlpha"), kShadowAlpha);
  const float pixelAngle = 2.0f * std::tan(glm::radians(camera.fieldOfViewDegrees()) * 0.5f) /
                           static_cast<float>(std::max(viewport.y, 1));
  glUniform1f(capsule_->uniformLocation("uPixelAngle"), pixelAngle);
  const int modeLocation = capsule_->uniformLocation("uMode");
  if (batches.shadows.count > 0) {
    // The stencil lets every floor pixel darken once, so overlapping limbs do not make
    // darker blotches.
    glUniform1i(modeLocation, 1);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    drawCapsules(batches.shadows.first, batches.shadows.count);
    glDisable(GL_STENCIL_TEST);
  }

  solid_->bind();
  glUniformMatrix4fv(solid_->uniformLocation("uViewProjection"), 1, GL_FALSE,
                     glm::value_ptr(viewProjection));
  glUniform3fv(solid_->uniformLocation("uEye"), 1, glm::value_ptr(eye));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDisable(GL_BLEND);
  drawInstances(spindle_, batches.bones.first, batches.bones.count);
  drawInstances(sphere_, batches.joints.first, batches.joints.count);

  // Translucent capsules do not write depth: they neither hide each other nor the live
  // bodies behind them.
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  capsule_->bind();
  glUniform1i(modeLocation, 0);
  drawCapsules(batches.trailPast.first, batches.trailPast.count);
  drawCapsules(batches.trailAhead.first, batches.trailAhead.count);
  drawCapsules(batches.ghostBones.first, batches.ghostBones.count);
  drawCapsules(batches.shellBones.first, batches.shellBones.count);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace chaoreo
