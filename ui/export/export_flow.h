#pragma once
// File → Export and File → Save Clip As BVH, from the user's pick to the file: the shown clip
// (with the timeline's play range offered) or the active variation as it plays, through the
// Export dialog and a background export (startExport). Outcomes go to the status bar through
// `showStatus`; errors are shown in a message box over `window`.

#include <QString>
#include <functional>

class QWidget;

namespace chaoreo {

class Document;

// (message, milliseconds to show it)
using StatusReporter = std::function<void(const QString& message, int timeoutMs)>;

// `variation`: the active variation with its accepted fills; else the shown clip.
void exportFromDocument(QWidget* window, const Document& document, bool variation,
                        StatusReporter showStatus);

void saveShownClipAsBvh(QWidget* window, const Document& document, StatusReporter showStatus);

}  // namespace chaoreo
