#pragma once
// Where the demo's motion is: the salsa take bundled with the editor (resources/demo,
// installed as share/chaoreo/demo), and as extras the BVH captures Debian's assimp-testmodels
// package installs (walking, boxing), else the shared salsa corpus beside the checkout.

#include <QString>
#include <QStringList>

namespace chaoreo {

struct DemoFiles {
  QString dance;        // the bundled dance take; empty when it is not installed
  QStringList extras;   // other real motion found on this machine, opened beside it
  QString explanation;  // where they come from, or what is missing when nothing was found

  // The dance first, then the extras.
  QStringList paths() const;
};

// The folder holding the bundled dance, or an empty string when neither the installed copy
// (next to the executable, ../share/chaoreo/demo) nor the source tree's has it.
QString bundledDemoFolder();

DemoFiles findDemoFiles();

}  // namespace chaoreo
