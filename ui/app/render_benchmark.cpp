// `chaoreo --bench-render [--size WxH] [--onion N] [--frames N] [FILE...]`: renderer speed.
#include <QElapsedTimer>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFramebufferObject>
#include <QTextStream>
#include <algorithm>
#include <vector>

#include "core/io/bvh_import.h"
#include "render/scene_renderer.h"
#include "ui/app/demo_files.h"
#include "ui/app/scripted_run.h"
#include "ui/document/editor_document.h"
#include "ui/viewer/scene_builder.h"

namespace chaoreo {

int runRenderBenchmark(const ScriptedRunOptions& options) {
  QTextStream out(stdout);
  QTextStream err(stderr);
  QStringList files = options.files;
  if (files.isEmpty()) files = findDemoFiles().paths.mid(0, 2);
  if (files.isEmpty()) {
    err << "bench-render: no BVH file given and no demo motion found\n";
    return 1;
  }
  if (files.size() == 1) files << files.front();  // two characters even from one file

  EditorDocument document;
  try {
    for (const QString& file : files.mid(0, 2)) {
      document.addClip(makeLoadedClip(loadBvh(file.toStdString())));
    }
  } catch (const std::exception& error) {
    err << "bench-render: " << error.what() << "\n";
    return 1;
  }
  document.setActiveClip(0);
  document.setCompareClip(1);
  ViewOptions view;
  view.onionSkins = true;
  view.onionCount = options.onionCount > 0 ? options.onionCount : 10;
  if (options.onionStep > 0) view.onionStep = options.onionStep;
  view.showTrail = options.trail;

  QOffscreenSurface surface;
  surface.setFormat(QSurfaceFormat::defaultFormat());
  surface.create();
  QOpenGLContext context;
  context.setFormat(QSurfaceFormat::defaultFormat());
  if (!context.create() || !context.makeCurrent(&surface)) {
    err << "bench-render: cannot create an OpenGL context\n";
    return 1;
  }
  QOpenGLFramebufferObjectFormat fboFormat;
  fboFormat.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
  fboFormat.setSamples(QSurfaceFormat::defaultFormat().samples());
  QOpenGLFramebufferObject framebuffer(options.size, fboFormat);
  framebuffer.bind();
  auto* gl = context.extraFunctions();
  SceneRenderer renderer;
  try {
    renderer.initialize();
  } catch (const std::exception& error) {
    err << "bench-render: " << error.what() << "\n";
    return 1;
  }

  OrbitCamera camera;
  {
    const RenderScene scene = buildScene(document, view);
    glm::vec3 low = scene.characters.front().pose.joints.front();
    glm::vec3 high = low;
    for (const auto& character : scene.characters) {
      for (const auto& p : character.pose.joints) {
        low = glm::min(low, p);
        high = glm::max(high, p);
      }
    }
    camera.frame(low, high, static_cast<float>(options.size.width()) / options.size.height());
  }

  const int frames = options.frames > 0 ? options.frames : 300;
  const int warmup = 20;
  std::vector<double> milliseconds, sceneMilliseconds;
  QElapsedTimer total;
  total.start();
  for (int i = 0; i < warmup + frames; ++i) {
    QElapsedTimer clock;
    clock.start();
    // Every frame does what the viewer does: forward kinematics of all postures, then draw.
    document.setCurrentFrame(i % std::max(document.frameCount(), 1));
    const RenderScene scene = buildScene(document, view);
    const double sceneMs = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
    renderer.render(scene, camera, glm::ivec2(options.size.width(), options.size.height()));
    gl->glFinish();  // count the rasterisation, not just the command submission
    if (i >= warmup) {
      milliseconds.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
      sceneMilliseconds.push_back(sceneMs);
    }
  }
  std::vector<double> sorted = milliseconds;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double p90 = sorted[sorted.size() * 9 / 10];
  const auto stats = renderer.lastStats();
  std::sort(sceneMilliseconds.begin(), sceneMilliseconds.end());
  const double sceneMedian = sceneMilliseconds[sceneMilliseconds.size() / 2];
  out << "bench-render: " << options.size.width() << "x" << options.size.height() << ", "
      << "2 characters, " << view.onionCount << " onion skins each side, trail "
      << (view.showTrail ? "on" : "off") << ", " << QSurfaceFormat::defaultFormat().samples()
      << "x MSAA\n"
      << "  renderer: "
      << reinterpret_cast<const char*>(gl->glGetString(GL_RENDERER)) << "\n"
      << "  instances per frame: " << stats.instances << ", draw calls: " << stats.drawCalls << "\n"
      << "  frames timed: " << frames << " (after " << warmup << " warm-up)\n"
      << "  median frame: " << QString::number(median, 'f', 2) << " ms -> "
      << QString::number(1000.0 / median, 'f', 1) << " fps (p90 "
      << QString::number(p90, 'f', 2) << " ms), of which building the scene (forward kinematics) "
      << QString::number(sceneMedian, 'f', 2) << " ms\n";
  framebuffer.release();
  return 0;
}

}  // namespace chaoreo
