// The editor's entry point: command-line parsing and wiring only; the editor is chaoreo_ui.
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QTextStream>

#include "app/gui/scripted/scripted_run.h"
#include "ui/app/dark_theme.h"
#include "ui/app/demo_tour.h"
#include "ui/app/software_rendering.h"
#include "ui/app/surface_format.h"
#include "ui/audio/sound_track_loader.h"
#include "ui/document/project_session.h"
#include "ui/main_window.h"

namespace {

QSize parseSize(const QString& text, bool* ok) {
  const QStringList parts = text.toLower().split('x');
  bool okW = false, okH = false;
  const QSize size =
      parts.size() == 2 ? QSize(parts[0].toInt(&okW), parts[1].toInt(&okH)) : QSize();
  *ok = okW && okH && size.width() >= 64 && size.height() >= 64 && size.width() <= 8192 &&
        size.height() <= 8192;
  return size;
}

}  // namespace

int main(int argc, char* argv[]) {
  QElapsedTimer sinceStart;  // the demo says how long a new user waited for it
  sinceStart.start();
  chaoreo::keepFreedMemoryForRendering();
  chaoreo::useEditorSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("Chaoreo");
  QApplication::setApplicationName("Chaoreo");
  QApplication::setApplicationVersion(QStringLiteral(CHAOREO_VERSION));
  chaoreo::applyDarkTheme(app);

  QCommandLineParser parser;
  parser.setApplicationDescription("Chaoreo choreography editor");
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption demo(
      "demo",
      "Open the bundled salsa take, train a grammar on it, generate a variation and select its "
      "jarring transitions (with --screenshot or --smoke-test too).");
  const QCommandLineOption smoke("smoke-test",
                                 "Open, load, play and draw, then exit (0: all went well).");
  const QCommandLineOption screenshot("screenshot", "Save a picture of the main window and exit.",
                                      "OUT.png");
  const QCommandLineOption bench("bench-render", "Time the renderer offscreen and exit.");
  const QCommandLineOption frame("frame", "Frame to show in the screenshot.", "N", "0");
  const QCommandLineOption size("size", "Window (screenshot) or framebuffer (benchmark) size.",
                                "WxH");
  const QCommandLineOption onion("onion", "Onion skins on each side (0: off).", "N", "0");
  const QCommandLineOption onionStep("onion-step", "Frames between onion skins.", "N", "0");
  const QCommandLineOption noTrail("no-trail", "Hide the root's floor trail.");
  const QCommandLineOption compare("compare", "Show the second file beside the first.");
  const QCommandLineOption sameSpace("same-space",
                                     "The compared clip shares the first one's space.");
  const QCommandLineOption selectHead("select-head", "Screenshot: pick the head joint.");
  const QCommandLineOption frames("frames", "Frames to play (smoke test) or time (benchmark).", "N",
                                  "0");
  const QCommandLineOption project("project", "Open a Chaoreo project.", "FILE.chaoreo");
  const QCommandLineOption audio(
      "audio", "Open a sound track (WAV, FLAC, Ogg, MP3) with the files.", "FILE");
  const QCommandLineOption workflow(
      "workflow",
      "Screenshot: train, generate a variation, select its jarring transitions and "
      "smooth N of them first.",
      "N");
  const QCommandLineOption panel(
      "panel", "Screenshot: bring this dock forward (attractor, variation, grammar).", "NAME");
  const QCommandLineOption viewOnly("view-only", "Screenshot: the 3D view alone, --size pixels.");
  const QCommandLineOption camera(
      "camera", "Screenshot: the camera view (front, side, top, audience).", "VIEW");
  parser.addOptions({demo, smoke, screenshot, bench, frame, size, onion, onionStep, noTrail,
                     compare, sameSpace, selectHead, frames, project, workflow, panel, viewOnly,
                     audio, camera});
  parser.addPositionalArgument("files", "BVH files to open.", "[FILE...]");
  parser.process(app);

  chaoreo::ScriptedRunOptions options;
  options.files = parser.positionalArguments();
  options.output = parser.value(screenshot);
  options.frame = parser.value(frame).toInt();
  options.onionCount = parser.value(onion).toInt();
  options.onionStep = parser.value(onionStep).toInt();
  options.trail = !parser.isSet(noTrail);
  options.compare = parser.isSet(compare);
  options.sameSpace = parser.isSet(sameSpace);
  options.selectJoint = parser.isSet(selectHead);
  options.frames = parser.value(frames).toInt();
  options.project = parser.value(project);
  options.audio = parser.value(audio);
  options.workflowSmooth = parser.isSet(workflow) ? parser.value(workflow).toInt() : -1;
  options.panel = parser.value(panel);
  options.viewOnly = parser.isSet(viewOnly);
  options.camera = parser.value(camera).toLower();
  options.demo = parser.isSet(demo);
  if (parser.isSet(size)) {
    bool ok = false;
    options.size = parseSize(parser.value(size), &ok);
    if (!ok) {
      QTextStream(stderr) << "chaoreo: --size wants WIDTHxHEIGHT (64..8192), got '"
                          << parser.value(size) << "'\n";
      return 2;
    }
  } else if (parser.isSet(bench)) {
    options.size = QSize(1280, 800);
  }

  if (parser.isSet(bench)) return chaoreo::runRenderBenchmark(options);
  if (parser.isSet(screenshot)) return chaoreo::runScreenshot(options);
  if (parser.isSet(smoke)) return chaoreo::runSmokeTest(options);

  chaoreo::MainWindow window(
      chaoreo::MainWindow::Options{.useSettings = true, .confirmClose = true});
  window.show();
  if (!options.project.isEmpty()) {
    window.project()->open(options.project);
  } else if (window.project()->offerRecovery()) {
    // The recovered session is open; files named too would be mixed into it.
  } else if (!options.files.isEmpty()) {
    window.openFiles(options.files);
  } else if (parser.isSet(demo)) {
    if (chaoreo::DemoTour* tour = window.openDemo()) {
      QObject::connect(tour, &chaoreo::DemoTour::finished, tour, [tour, &sinceStart](bool ready) {
        const chaoreo::DemoTour::Timings& t = tour->timings();
        QTextStream out(stdout);
        out << "chaoreo: " << tour->message() << "\n";
        if (ready) {
          out << "chaoreo: demo ready " << sinceStart.elapsed() << " ms after start (files "
              << t.openMs << " ms, training " << t.trainMs << " ms, variation " << t.generateMs
              << " ms)\n";
        }
      });
    }
  }
  if (!options.audio.isEmpty()) window.soundLoader()->open(options.audio);
  return app.exec();
}
