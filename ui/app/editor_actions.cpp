#include "ui/app/editor_actions.h"

#include <QCoreApplication>
#include <QUndoStack>

#include "ui/app/app_icon.h"
#include "ui/app/make_action.h"

namespace chaoreo {
namespace {
QString tr(const char* text) {
  return QCoreApplication::translate("EditorActions", text);
}
}  // namespace

EditorActions createEditorActions(QObject* parent, QUndoStack* undoStack) {
  EditorActions a;
  a.newProject = makeAction(parent, tr("&New Project"), "", QKeySequence::New);
  a.openProject = makeAction(parent, tr("Open &Project…"), "", Qt::CTRL | Qt::SHIFT | Qt::Key_O,
                             tr("Open a Chaoreo project"));
  a.saveProject =
      makeAction(parent, tr("&Save Project"), "save", QKeySequence::Save, tr("Save the project"));
  a.saveProjectAs =
      makeAction(parent, tr("Save Project &As…"), "", Qt::CTRL | Qt::SHIFT | Qt::Key_S);
  a.open =
      makeAction(parent, tr("&Open…"), "open", QKeySequence::Open, tr("Open BVH motion files"));
  a.openDemo = makeAction(parent, tr("Open &Demo"), "demo", {});
  a.openSoundTrack =
      makeAction(parent, tr("Open &Sound Track…"), "", {},
                 tr("Music for the project: its waveform, beats and counts on the timeline"));
  a.openSoundTrack->setObjectName("openSoundTrack");
  a.saveClipAs =
      makeAction(parent, tr("Save Clip As &BVH…"), "", {}, tr("Save the shown clip as a BVH file"));
  a.saveClipAs->setIconText(tr("Save BVH…"));  // the toolbar's word, short enough for 1366 px
  a.exportClip = makeAction(parent, tr("&Export Clip…"), "", Qt::CTRL | Qt::Key_E,
                            tr("Export the shown clip as BVH or glTF"));
  a.exportVariation =
      makeAction(parent, tr("Export &Variation…"), "", Qt::CTRL | Qt::SHIFT | Qt::Key_E,
                 tr("Export the active variation, with its accepted fills"));
  a.exportVideo = makeAction(parent, tr("Export Vi&deo…"), "", {},
                             tr("Render the 3D view to an MP4 video to share"));
  a.quit = makeAction(parent, tr("&Quit"), "", QKeySequence::Quit);
  a.undo = undoStack->createUndoAction(parent, tr("&Undo"));
  a.undo->setIcon(editorIcon("undo"));
  a.undo->setShortcut(QKeySequence::Undo);
  a.redo = undoStack->createRedoAction(parent, tr("&Redo"));
  a.redo->setIcon(editorIcon("redo"));
  // Not QKeySequence::Redo: on Linux it holds Ctrl+Shift+Z too, and a duplicate is ambiguous.
  a.redo->setShortcuts(
      {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  a.addMarker = makeAction(parent, tr("Add &Marker"), "marker", Qt::Key_M,
                           tr("Add a marker at the playhead"));
  a.setInPoint = makeAction(parent, tr("Set &In Point"), "in-point", Qt::Key_I,
                            tr("Start the play range here"));
  a.setOutPoint = makeAction(parent, tr("Set &Out Point"), "out-point", Qt::Key_O,
                             tr("End the play range here"));
  a.clearRange = makeAction(parent, tr("&Clear In/Out Range"), "", Qt::ALT | Qt::Key_X);
  a.playPause = makeAction(parent, tr("&Play"), "play", Qt::Key_Space, tr("Play / pause"));
  a.stepBackward =
      makeAction(parent, tr("Step &Back"), "step-back", Qt::Key_Left, tr("Previous frame"));
  a.stepForward =
      makeAction(parent, tr("Step &Forward"), "step-forward", Qt::Key_Right, tr("Next frame"));
  a.goToStart =
      makeAction(parent, tr("Go to &Start"), "to-start", Qt::Key_Home, tr("Go to the in point"));
  a.goToEnd =
      makeAction(parent, tr("Go to &End"), "to-end", Qt::Key_End, tr("Go to the out point"));
  a.loop = makeAction(parent, tr("&Loop"), "loop", Qt::Key_L, tr("Loop over the in/out range"));
  a.loop->setCheckable(true);
  a.frameCharacters = makeAction(parent, tr("&Frame Characters"), "frame", Qt::Key_F,
                                 tr("Point the camera at the dancers"));
  a.followRoot = makeAction(parent, tr("Follow the &Dancer"), "follow", Qt::Key_R,
                            tr("The camera slides with the dancer over the floor"));
  a.followRoot->setCheckable(true);
  // Ctrl+digit, not a bare digit: digits are typed into the number fields. The numpad keys
  // Blender users reach for come second (a digit typed in a field still goes to the field).
  auto cameraView = [parent](const QString& text, Qt::Key digit, Qt::Key numpad,
                             const QString& tip) {
    QAction* action = makeAction(parent, text, "", Qt::CTRL | digit, tip);
    action->setShortcuts(
        {QKeySequence(Qt::CTRL | digit), QKeySequence(Qt::KeypadModifier | numpad)});
    return action;
  };
  a.viewFront = cameraView(tr("F&ront View"), Qt::Key_1, Qt::Key_1,
                           tr("Look at the stage from its front, level"));
  a.viewSide = cameraView(tr("&Side View"), Qt::Key_2, Qt::Key_3,
                          tr("Look at the stage from its right side, level"));
  a.viewTop = cameraView(tr("&Top View"), Qt::Key_3, Qt::Key_7, tr("Look down on the stage"));
  a.viewAudience = cameraView(tr("&Audience View"), Qt::Key_4, Qt::Key_0,
                              tr("The stage as the audience sees it: from the front, at a "
                                 "standing person's eye height"));
  a.onionSkins = makeAction(parent, tr("&Onion Skins"), "onion", Qt::Key_K,
                            tr("Ghosts of the postures before and after"));
  a.onionSkins->setCheckable(true);
  a.trail = makeAction(parent, tr("Root &Trail"), "trail", Qt::Key_T,
                       tr("The dancer's path on the floor"));
  a.trail->setCheckable(true);
  a.sideBySide = makeAction(parent, tr("Compared Clip &Beside"), "", Qt::Key_B);
  a.sideBySide->setCheckable(true);
  a.zoomIn = makeAction(parent, tr("Zoom &In"), "", QKeySequence::ZoomIn);
  a.zoomOut = makeAction(parent, tr("Zoom O&ut"), "", QKeySequence::ZoomOut);
  a.resetLayout = makeAction(parent, tr("Reset &Layout"), "", {});
  a.shortcutSheet = makeAction(parent, tr("&Keyboard Shortcuts"), "", QKeySequence::HelpContents,
                               tr("Every key and mouse gesture of the editor"));
  a.about = makeAction(parent, tr("&About Chaoreo"), "", {});
  return a;
}

}  // namespace chaoreo
