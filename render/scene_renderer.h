#pragma once
// Draws a RenderScene with OpenGL 3.3 core: gradient background, a ground grid that fades
// out, flattened shadows as a contact cue, bones as shaded spindles, joints as spheres,
// translucent onion skins and the root's trail. What is drawn is built on the CPU by
// buildBatches (render_batches.h); this class uploads it and runs the GL passes. All bodies
// are instanced, so the cost is a handful of draw calls however many characters and ghosts
// are shown. Onion skins, trails and shadows are capsule quads cut out by the fragment shader
// (two triangles each): Mesa's llvmpipe pays per triangle, and those are most of the
// instances.

#include <QOpenGLBuffer>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <glm/vec2.hpp>
#include <memory>
#include <vector>

#include "render/orbit_camera.h"
#include "render/primitive_mesh.h"
#include "render/render_batches.h"
#include "render/render_scene.h"

namespace chaoreo {

class SceneRenderer : protected QOpenGLExtraFunctions {
 public:
  SceneRenderer();
  ~SceneRenderer();  // the context used by initialize() must be current
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Compiles the shaders and uploads the meshes. Needs a current OpenGL 3.3 core context.
  // Throws std::runtime_error with the compiler log when a shader does not build.
  void initialize();
  bool initialized() const { return initialized_; }

  // Draws into the currently bound framebuffer, which must have depth and stencil.
  void render(const RenderScene& scene, const OrbitCamera& camera, const glm::ivec2& viewport);

  struct Stats {
    int instances = 0;
    int drawCalls = 0;
    int triangles = 0;  // submitted, all passes
  };
  Stats lastStats() const { return stats_; }

 private:
  struct Mesh {
    QOpenGLVertexArrayObject vao;
    QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
    int indexCount = 0;
  };

  void uploadMesh(Mesh& mesh, const PrimitiveMesh& data);
  void drawInstances(Mesh& mesh, int first, int count);
  void drawCapsules(int first, int count);
  void drawBackground();
  void drawGround(const RenderScene& scene, const glm::mat4& viewProjection);

  bool initialized_ = false;
  Stats stats_;
  std::unique_ptr<QOpenGLShaderProgram> solid_, ground_, capsule_, backdrop_;
  Mesh sphere_, spindle_;
  QOpenGLVertexArrayObject capsuleVao_;
  QOpenGLBuffer capsuleCorners_{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer capsuleBuffer_{QOpenGLBuffer::VertexBuffer};
  QOpenGLVertexArrayObject groundVao_;
  QOpenGLBuffer groundCorners_{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer instanceBuffer_{QOpenGLBuffer::VertexBuffer};
  RenderBatches batches_;  // this frame's instances (buildBatches), their memory reused
};

}  // namespace chaoreo
