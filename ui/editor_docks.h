#pragma once
// The main window's docks, made and arranged in one place: corpus browser, grammar and
// vocabulary on the left; inspector, variation panel, attractor and transition graph on the
// right; timeline and variation track along the bottom. all() is the one list the Panels menu
// and Reset Layout walk.

#include <vector>

class QDockWidget;
class QMainWindow;

namespace chaoreo {

class AttractorDock;
class CorpusBrowserDock;
class Document;
class GrammarDock;
class InspectorDock;
class PlaybackController;
class TimelineDock;
class TransitionGraphDock;
class VariationInspectorDock;
class VariationTrackDock;
class ViewerWidget;
class VocabularyDock;
class WorkflowController;
struct EditorActions;

struct EditorDocks {
  CorpusBrowserDock* corpus = nullptr;
  InspectorDock* inspector = nullptr;
  TimelineDock* timeline = nullptr;
  GrammarDock* grammar = nullptr;
  VariationInspectorDock* variationInspector = nullptr;
  AttractorDock* attractor = nullptr;
  TransitionGraphDock* graph = nullptr;
  VocabularyDock* vocabulary = nullptr;
  VariationTrackDock* variationTrack = nullptr;

  // Every dock, in the Panels menu's order.
  std::vector<QDockWidget*> all() const;
};

// Makes the docks as children of `window` and lays them out (the default layout).
EditorDocks createEditorDocks(QMainWindow* window, Document* document, WorkflowController* workflow,
                              ViewerWidget* viewer, PlaybackController* playback,
                              const EditorActions& actions);

}  // namespace chaoreo
