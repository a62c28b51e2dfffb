// `chaoreo --bench-render [--size WxH] [--onion N] [--onion-step N] [--frames N] [FILE...]`:
// how fast the editor draws what a user sees. The main window is shown with its docks, its
// 3D view resized to WxH (default 1280×800), two characters with onion skins and trails, and
// every timed frame is a whole window update: scene building, rendering, Qt's composition of
// the widgets and the swap to the X server. The renderer alone, in an offscreen framebuffer of
// the same size, is timed as well, to tell the drawing from the composition.
#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFramebufferObject>
#include <QScreen>
#include <QTextStream>
#include <algorithm>
#include <utility>
#include <vector>

#include "app/gui/scripted/scripted_run.h"
#include "app/gui/scripted/window_script.h"
#include "render/scene_renderer.h"
#include "ui/viewer/scene_builder.h"
#include "ui/viewer/viewer_widget.h"

namespace chaoreo {
namespace {

constexpr int kWarmupFrames = 20;

struct FrameTimes {
  double median = 0.0;
  double p90 = 0.0;
};

FrameTimes summarize(std::vector<double> milliseconds) {
  std::sort(milliseconds.begin(), milliseconds.end());
  return {milliseconds[milliseconds.size() / 2], milliseconds[milliseconds.size() * 9 / 10]};
}

QString describe(const FrameTimes& times) {
  return QString::number(times.median, 'f', 2) + " ms -> " +
         QString::number(1000.0 / times.median, 'f', 1) + " fps (p90 " +
         QString::number(times.p90, 'f', 2) + " ms)";
}

// Grows or shrinks the window until its viewer has exactly `size` pixels.
bool sizeViewer(MainWindow& window, const QSize& size) {
  for (int attempt = 0; attempt < 6 && window.viewer()->size() != size; ++attempt) {
    window.resize(window.size() + size - window.viewer()->size());
    waitForPaint(window);
  }
  return window.viewer()->size() == size;
}

// Whole-window frames: each advances the document one frame and waits for the swap.
std::vector<double> timeWindowFrames(MainWindow& window, int frames) {
  ViewerWidget* viewer = window.viewer();
  Document* document = window.document();
  int swaps = 0;
  const auto connection =
      QObject::connect(viewer, &ViewerWidget::frameDrawn, [&swaps] { ++swaps; });
  std::vector<double> milliseconds;
  const int start = document->currentFrame();
  for (int i = 0; i < kWarmupFrames + frames; ++i) {
    QElapsedTimer clock;
    clock.start();
    const int before = swaps;
    document->setCurrentFrame((start + i + 1) % std::max(document->frameCount(), 1));
    while (swaps == before && clock.elapsed() < 5000) {
      QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 50);
    }
    if (i >= kWarmupFrames)
      milliseconds.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
  }
  QObject::disconnect(connection);
  return milliseconds;
}

struct OffscreenResult {
  std::vector<double> milliseconds;
  SceneRenderer::Stats stats;
  QImage lastFrame;
  std::vector<std::pair<QString, double>> parts;  // median frame time without one part
  QString error;
};

// The renderer alone, into a framebuffer object of the viewer's size, with the viewer's camera.
OffscreenResult timeOffscreenFrames(MainWindow& window, const QSize& size, int frames) {
  OffscreenResult result;
  QOffscreenSurface surface;
  surface.setFormat(QSurfaceFormat::defaultFormat());
  surface.create();
  QOpenGLContext context;
  context.setFormat(QSurfaceFormat::defaultFormat());
  if (!context.create() || !context.makeCurrent(&surface)) {
    result.error = "cannot create an offscreen OpenGL context";
    return result;
  }
  QOpenGLFramebufferObjectFormat fboFormat;
  fboFormat.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
  fboFormat.setSamples(QSurfaceFormat::defaultFormat().samples());
  {
    QOpenGLFramebufferObject framebuffer(size, fboFormat);
    framebuffer.bind();
    SceneRenderer renderer;
    try {
      renderer.initialize();
    } catch (const std::exception& error) {
      result.error = QString::fromStdString(error.what());
      return result;
    }
    Document* document = window.document();
    const ViewOptions view = window.viewer()->options();
    const OrbitCamera camera = window.viewer()->camera();
    auto timeFrames = [&](int count, const ViewOptions& shown, bool grid, bool shadows) {
      std::vector<double> milliseconds;
      for (int i = 0; i < kWarmupFrames + count; ++i) {
        QElapsedTimer clock;
        clock.start();
        const int frame = (document->currentFrame() + 1) % std::max(document->frameCount(), 1);
        document->setCurrentFrame(frame);
        RenderScene scene = buildScene(*document, shown);
        scene.showGrid = scene.showGrid && grid;
        scene.showShadows = scene.showShadows && shadows;
        renderer.render(scene, camera, glm::ivec2(size.width(), size.height()));
        context.extraFunctions()->glFinish();  // count the rasterisation, not just the commands
        if (i >= kWarmupFrames)
          milliseconds.push_back(static_cast<double>(clock.nsecsElapsed()) * 1e-6);
      }
      return milliseconds;
    };
    result.milliseconds = timeFrames(frames, view, true, true);
    result.stats = renderer.lastStats();
    result.lastFrame = framebuffer.toImage();
    framebuffer.bind();  // toImage() of a multisampled framebuffer leaves its resolve target bound
    // What each part costs: the same frames without it.
    const int partFrames = std::max(frames / 3, 10);
    ViewOptions noGhosts = view;
    noGhosts.onionSkins = false;
    ViewOptions noTrail = view;
    noTrail.showTrail = false;
    result.parts.push_back(
        {"without onion skins", summarize(timeFrames(partFrames, noGhosts, true, true)).median});
    result.parts.push_back(
        {"without ground grid", summarize(timeFrames(partFrames, view, false, true)).median});
    result.parts.push_back(
        {"without shadows", summarize(timeFrames(partFrames, view, true, false)).median});
    result.parts.push_back(
        {"without trails", summarize(timeFrames(partFrames, noTrail, true, true)).median});
    framebuffer.release();
  }  // the renderer and the framebuffer are destroyed while their context is current
  context.doneCurrent();
  return result;
}

}  // namespace

int runRenderBenchmark(const ScriptedRunOptions& options) {
  QTextStream out(stdout);
  QTextStream err(stderr);
  ScriptedRunOptions run = options;
  if (run.files.size() == 1) run.files << run.files.front();  // two characters even from one file
  run.compare = true;
  run.onionCount = options.onionCount > 0 ? options.onionCount : 10;

  MainWindow window(MainWindow::Options{.useSettings = false});
  window.show();
  if (!openForScript(window, run)) {
    err << "bench-render: could not open the motion\n";
    return 1;
  }
  if (window.document()->compareClipIndex() < 0) {
    err << "bench-render: two characters are needed; the demo or the files gave one\n";
    return 1;
  }
  if (!sizeViewer(window, options.size)) {
    err << "bench-render: the 3D view could not be made " << options.size.width() << "x"
        << options.size.height() << " (it is " << window.viewer()->width() << "x"
        << window.viewer()->height() << "); use a larger X screen\n";
    return 1;
  }
  const QRect screen = window.screen()->geometry();
  if (!screen.contains(window.frameGeometry())) {
    err << "bench-render: warning: the window (" << window.width() << "x" << window.height()
        << ") does not fit the screen (" << screen.width() << "x" << screen.height()
        << "); the X server may skip what is outside\n";
  }
  window.viewer()->frameCharacters();
  waitForPaint(window);

  const int frames = options.frames > 0 ? options.frames : 300;
  const FrameTimes windowTimes = summarize(timeWindowFrames(window, frames));
  const OffscreenResult offscreen = timeOffscreenFrames(window, options.size, frames);
  if (!offscreen.error.isEmpty()) {
    err << "bench-render: " << offscreen.error << "\n";
    return 1;
  }
  const FrameTimes offscreenTimes = summarize(offscreen.milliseconds);
  // CHAOREO_BENCH_IMAGES=DIR keeps the last frame of each run, to check what was timed.
  const QString imageDir = qEnvironmentVariable("CHAOREO_BENCH_IMAGES");
  if (!imageDir.isEmpty()) {
    offscreen.lastFrame.save(imageDir + "/bench-offscreen.png");
    window.viewer()->grabFramebuffer().save(imageDir + "/bench-viewer.png");
    window.grab().save(imageDir + "/bench-window.png");
  }
  const ViewOptions view = window.viewer()->options();
  out << "bench-render: 3D view " << options.size.width() << "x" << options.size.height()
      << " in a " << window.width() << "x" << window.height() << " main window, "
      << "2 characters, " << view.onionCount << " onion skins each side (every " << view.onionStep
      << " frames), trail " << (view.showTrail ? "on" : "off") << ", "
      << QSurfaceFormat::defaultFormat().samples() << "x MSAA\n"
      << "  renderer: " << window.viewer()->rendererName() << "\n"
      << "  instances per frame: " << offscreen.stats.instances
      << ", draw calls: " << offscreen.stats.drawCalls << "\n"
      << "  frames timed: " << frames << " each (after " << kWarmupFrames << " warm-up)\n"
      << "  main window, whole frames (draw + compose + swap): median " << describe(windowTimes)
      << "\n"
      << "  renderer alone, offscreen with glFinish: median " << describe(offscreenTimes) << "\n"
      << "    triangles per frame: " << offscreen.stats.triangles << "\n";
  for (const auto& [name, median] : offscreen.parts) {
    out << "    " << name << ": " << QString::number(median, 'f', 2) << " ms\n";
  }
  window.close();
  return 0;
}

}  // namespace chaoreo
