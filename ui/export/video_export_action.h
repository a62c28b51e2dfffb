#pragma once
// File -> Export Video as the main window runs it: asks with VideoExportDialog, gathers what
// the 3D view shows (clips, look, camera) and starts a VideoExportTask. Kept here so that the
// main window only adds the action.

#include <QString>
#include <functional>

class QWidget;

namespace chaoreo {

class Document;
class ViewerWidget;
class VideoExportTask;

// `status` shows a line in the status bar. Returns the started task (null when the user
// cancelled the dialog or nothing is open); it deletes itself when done.
VideoExportTask* exportVideoOfView(QWidget* parent, const Document& document, ViewerWidget& viewer,
                                   const std::function<void(const QString&)>& status);

}  // namespace chaoreo
