#include "ui/editor_docks.h"

#include <QMainWindow>

#include "ui/app/dock_scrolling.h"
#include "ui/app/editor_actions.h"
#include "ui/corpus/corpus_browser_dock.h"
#include "ui/graph/transition_graph_dock.h"
#include "ui/inspector/inspector_dock.h"
#include "ui/timeline/timeline_dock.h"
#include "ui/vocabulary/vocabulary_dock.h"
#include "ui/workflow/attractor_dock.h"
#include "ui/workflow/grammar_dock.h"
#include "ui/workflow/variation_inspector_dock.h"
#include "ui/workflow/variation_track.h"
#include "ui/workflow/variation_track_dock.h"

namespace chaoreo {

std::vector<QDockWidget*> EditorDocks::all() const {
  return {corpus,    inspector, timeline,   grammar,       variationInspector,
          attractor, graph,     vocabulary, variationTrack};
}

EditorDocks createEditorDocks(QMainWindow* window, Document* document, WorkflowController* workflow,
                              ViewerWidget* viewer, PlaybackController* playback,
                              const EditorActions& actions) {
  EditorDocks d;
  d.corpus = new CorpusBrowserDock(document, actions.open, window);
  window->addDockWidget(Qt::LeftDockWidgetArea, d.corpus);
  d.inspector = new InspectorDock(document, viewer, window);
  window->addDockWidget(Qt::RightDockWidgetArea, d.inspector);
  d.timeline = new TimelineDock(document, playback, actions, window);
  window->addDockWidget(Qt::BottomDockWidgetArea, d.timeline);
  // The timeline spans the full width under the side docks, as in animation tools.
  window->setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);
  window->setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
  d.grammar = new GrammarDock(document, workflow, window);
  window->addDockWidget(Qt::LeftDockWidgetArea, d.grammar);
  window->tabifyDockWidget(d.corpus, d.grammar);
  d.vocabulary = new VocabularyDock(document, workflow, window);
  window->addDockWidget(Qt::LeftDockWidgetArea, d.vocabulary);
  window->tabifyDockWidget(d.grammar, d.vocabulary);
  d.corpus->raise();
  // Right: the inspectors above, the attractor and the transition graph below them.
  d.attractor = new AttractorDock(document, workflow, window);
  window->addDockWidget(Qt::RightDockWidgetArea, d.attractor, Qt::Vertical);
  d.variationInspector = new VariationInspectorDock(document, workflow, window);
  window->tabifyDockWidget(d.inspector, d.variationInspector);
  d.graph = new TransitionGraphDock(document, window);
  window->tabifyDockWidget(d.attractor, d.graph);
  d.attractor->raise();
  d.inspector->raise();
  d.variationTrack = new VariationTrackDock(document, workflow, window);
  window->addDockWidget(Qt::BottomDockWidgetArea, d.variationTrack);
  window->splitDockWidget(d.timeline, d.variationTrack, Qt::Vertical);
  d.variationTrack->track()->setRuler(d.timeline->ruler());  // a frame has one x in both
  // Tall panels scroll, so the window fits a 1366x768 laptop; the strips under the view are
  // always shown whole.
  letDocksScroll(window, {d.timeline, d.variationTrack});
  window->resizeDocks({d.corpus, d.inspector}, {420, 360}, Qt::Horizontal);
  // The bottom docks as tall as their content asks (the ruler and the track uncut), not
  // squeezed to their scrolling minimum while the 3D view takes the rest.
  window->resizeDocks({d.timeline, d.variationTrack},
                      {d.timeline->sizeHint().height(), d.variationTrack->sizeHint().height()},
                      Qt::Vertical);
  return d;
}

}  // namespace chaoreo
