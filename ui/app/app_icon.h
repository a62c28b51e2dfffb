#pragma once
// Icons of the editor, drawn as SVG in resources/icons and tinted for the dark theme.

#include <QIcon>
#include <QString>

namespace chaoreo {

// The icon ":/icons/<name>.svg"; a null icon if there is none.
QIcon editorIcon(const QString& name);

}  // namespace chaoreo
