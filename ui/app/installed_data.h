#pragma once
// Finds a folder of data the editor ships (the demo take, the user guide): installed beside the
// executable (bin/../share/chaoreo/...), so a relocated install finds its own copy, else, run
// from a build tree, the source tree's.

#include <QString>

namespace chaoreo {

// The first of `fromExecutable` (relative to the executable's folder) and `inSourceTree`
// holding `marker`, cleaned; empty when neither does.
QString findInstalledData(const QString& fromExecutable, const QString& inSourceTree,
                          const QString& marker);

}  // namespace chaoreo
