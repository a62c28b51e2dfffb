#include "ui/workflow/workflow_actions.h"

#include <QCoreApplication>

#include "ui/app/make_action.h"

namespace chaoreo {
namespace {
QString tr(const char* text) {
  return QCoreApplication::translate("WorkflowActions", text);
}
}  // namespace

WorkflowActions createWorkflowActions(QObject* parent) {
  WorkflowActions a;
  a.trainGrammar = makeAction(parent, tr("&Train Grammar…"), "", Qt::CTRL | Qt::Key_T,
                              tr("Learn the grammar from the clips marked as training corpus"));
  a.loadModel =
      makeAction(parent, tr("&Load Grammar Model…"), "", {}, tr("Open a trained model file"));
  a.saveModel =
      makeAction(parent, tr("Sa&ve Grammar Model…"), "", {}, tr("Save the trained model"));
  a.generateVariation = makeAction(parent, tr("&Generate Variation"), "", Qt::CTRL | Qt::Key_G,
                                   tr("Make a chaotic variation of the shown clip"));
  a.selectJarring = makeAction(parent, tr("Select &Jarring Transitions"), "", Qt::CTRL | Qt::Key_J,
                               tr("Select every jarring transition not yet smoothed"));
  a.smooth = makeAction(parent, tr("&Smooth Selected"), "", Qt::CTRL | Qt::Key_M,
                        tr("Search the grammar for in-between motion at the selected transitions"));
  a.acceptFills = makeAction(parent, tr("&Accept Smoothing"), "", Qt::CTRL | Qt::Key_Return,
                             tr("Keep the previewed fills"));
  a.rejectFills = makeAction(parent, tr("&Reject Smoothing"), "", Qt::CTRL | Qt::Key_Backspace,
                             tr("Throw the previewed fills away"));
  // Toolbars and the track's buttons show the short words (iconText), menus the full names:
  // with the full names the two toolbars did not fit a 1366-pixel-wide window.
  a.trainGrammar->setIconText(tr("Train"));
  a.generateVariation->setIconText(tr("Generate"));
  a.selectJarring->setIconText(tr("Select Jarring"));
  a.smooth->setIconText(tr("Smooth"));
  a.acceptFills->setIconText(tr("Accept"));
  a.rejectFills->setIconText(tr("Reject"));
  return a;
}

}  // namespace chaoreo
