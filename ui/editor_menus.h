#pragma once
// The main window's menu bar (File, Edit, View, Grammar, Variation, Playback, Help) and its
// two toolbars (the icons; the workflow's steps as words), all from the shared actions.

class QMainWindow;
class QMenu;

namespace chaoreo {

class PlaybackController;
struct EditorActions;
struct EditorDocks;
struct WorkflowActions;

// Returns File → Open Recent, which the window fills with its recent files.
QMenu* createMenus(QMainWindow* window, const EditorActions& actions,
                   const WorkflowActions& workflow, const EditorDocks& docks,
                   PlaybackController* playback);

void createToolBars(QMainWindow* window, const EditorActions& actions,
                    const WorkflowActions& workflow);

}  // namespace chaoreo
