#pragma once
// The editor's commands as QActions, made once by the main window and shared by its menus,
// toolbar and docks, so every button and shortcut does exactly the same thing. The
// workflow's own steps are WorkflowActions (ui/workflow/workflow_actions.h).

#include <QAction>

class QUndoStack;

namespace chaoreo {

struct EditorActions {
  // File
  QAction* newProject = nullptr;
  QAction* openProject = nullptr;
  QAction* saveProject = nullptr;
  QAction* saveProjectAs = nullptr;
  QAction* open = nullptr;
  QAction* openDemo = nullptr;
  QAction* openSoundTrack = nullptr;  // File -> Open Sound Track: the project's music
  QAction* saveClipAs = nullptr;
  QAction* exportClip = nullptr;       // File -> Export: the shown clip
  QAction* exportVariation = nullptr;  // the active variation with its accepted fills
  QAction* exportVideo = nullptr;      // File -> Export Video: the 3D view as MP4
  QAction* quit = nullptr;
  // Edit
  QAction* undo = nullptr;
  QAction* redo = nullptr;
  QAction* addMarker = nullptr;
  QAction* setInPoint = nullptr;
  QAction* setOutPoint = nullptr;
  QAction* clearRange = nullptr;
  // Playback
  QAction* playPause = nullptr;
  QAction* stepBackward = nullptr;
  QAction* stepForward = nullptr;
  QAction* goToStart = nullptr;
  QAction* goToEnd = nullptr;
  QAction* loop = nullptr;
  // View
  QAction* frameCharacters = nullptr;
  QAction* followRoot = nullptr;
  // Standard camera views (Ctrl+1..4; numpad 1, 3, 7, 0 as in Blender).
  QAction* viewFront = nullptr;
  QAction* viewSide = nullptr;
  QAction* viewTop = nullptr;
  QAction* viewAudience = nullptr;
  QAction* onionSkins = nullptr;
  QAction* trail = nullptr;
  QAction* sideBySide = nullptr;
  QAction* zoomIn = nullptr;
  QAction* zoomOut = nullptr;
  QAction* resetLayout = nullptr;
  // Help
  QAction* shortcutSheet = nullptr;
  QAction* about = nullptr;
};

// Texts, icons, shortcuts and tips (undo and redo follow `undoStack`); not connected yet.
EditorActions createEditorActions(QObject* parent, QUndoStack* undoStack);

}  // namespace chaoreo
