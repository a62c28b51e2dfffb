#pragma once
// Real motion to open when the editor starts in demo mode: the BVH captures Debian's
// assimp-testmodels package installs, else the shared salsa corpus beside the checkout.

#include <QString>
#include <QStringList>

namespace chaoreo {

struct DemoFiles {
  QStringList paths;    // empty when nothing was found
  QString explanation;  // where they come from, or what to install when nothing was found
};

DemoFiles findDemoFiles();

}  // namespace chaoreo
