#pragma once
// Runs of the editor that need no user: used by tests, the README's images and benchmark.
// Each returns the process exit status and writes what it did to stdout (errors to stderr).

#include <QSize>
#include <QString>
#include <QStringList>

namespace chaoreo {

struct ScriptedRunOptions {
  QStringList files;       // BVH files to open; empty: the demo clips
  QString output;          // screenshot: PNG path
  int frame = 0;           // screenshot: frame to show
  QSize size{1600, 1000};  // window (screenshot) or framebuffer (benchmark) size
  int onionCount = 0;      // ghosts on each side; 0: onion skins off
  int onionStep = 0;       // frames between ghosts; 0: the viewer's default
  bool trail = true;
  bool compare = false;      // show the second file beside the first
  bool sameSpace = false;    // the compared clip shares the first one's space (a couple)
  bool selectJoint = false;  // screenshot: pick the head joint, to show its label
  int frames = 0;            // smoke test: frames to play; benchmark: frames to time (0: default)
  QString project;           // a project to open instead of files
  QString audio;             // a sound track to open with them (--audio)
  int workflowSmooth = -1;   // >= 0: train, generate, select jarring, smooth and accept this many
  QString panel;             // screenshot: dock to bring forward ("attractor", "variation"...)
  bool viewOnly = false;     // screenshot: only the 3D view, `size` pixels (docks hidden)
  QString camera;            // screenshot: front, side, top or audience view (empty: framed)
  bool demo = false;         // no files: run the demo's tour (train, vary, select jarring) first
};

// Opens the files (or the demo), plays `frames` frames drawing each, plays in real time for
// half a second, and exits 0 when everything loaded and drew; 1 otherwise.
int runSmokeTest(const ScriptedRunOptions& options);

// Saves a picture of the whole main window showing `frame`.
int runScreenshot(const ScriptedRunOptions& options);

// Times the renderer alone in an offscreen framebuffer: two characters (the first file twice
// when only one is given), onion skins, trail. Prints the median frame time and frame rate.
int runRenderBenchmark(const ScriptedRunOptions& options);

}  // namespace chaoreo
