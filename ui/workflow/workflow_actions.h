#pragma once
// The variation workflow's steps as QActions, shared by the Grammar and Variation menus, the
// Workflow toolbar and the docks' buttons. WorkflowController connects and enables them.

#include <QAction>

namespace chaoreo {

struct WorkflowActions {
  QAction* trainGrammar = nullptr;
  QAction* loadModel = nullptr;
  QAction* saveModel = nullptr;
  QAction* generateVariation = nullptr;
  QAction* selectJarring = nullptr;
  QAction* smooth = nullptr;
  QAction* acceptFills = nullptr;
  QAction* rejectFills = nullptr;
};

// Texts, shortcuts and tips; not connected yet.
WorkflowActions createWorkflowActions(QObject* parent);

}  // namespace chaoreo
