#include "ui/app/demo_files.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace chaoreo {
namespace {

QStringList bvhFilesIn(const QString& folder) {
  QStringList paths;
  const QDir dir(folder);
  for (const QFileInfo& file : dir.entryInfoList({"*.bvh"}, QDir::Files, QDir::Name)) {
    paths << file.absoluteFilePath();
  }
  return paths;
}

}  // namespace

DemoFiles findDemoFiles() {
  // Debian's assimp-testmodels (scripts/install-deps.sh installs it): CMU captures and a
  // boxing take, so a fresh machine has real motion without the shared corpus.
  const QString assimp = QStringLiteral("/usr/share/assimp/models/BVH");
  if (QStringList paths = bvhFilesIn(assimp); !paths.isEmpty()) {
    return {paths, QCoreApplication::translate("Demo", "Demo: motion captures from Debian's "
                                                       "assimp-testmodels (%1)")
                       .arg(assimp)};
  }
  // Then the shared corpus ($CHAOREO_CORPUS or ../shared/corpus beside the working directory).
  QStringList roots;
  if (const QByteArray env = qgetenv("CHAOREO_CORPUS"); !env.isEmpty()) roots << QString::fromLocal8Bit(env);
  roots << QDir::current().absoluteFilePath("../shared/corpus");
  for (const QString& root : roots) {
    if (QStringList paths = bvhFilesIn(root + "/cmu-salsa-beemsoft"); !paths.isEmpty()) {
      return {paths, QCoreApplication::translate("Demo", "Demo: CMU salsa from %1").arg(root)};
    }
  }
  return {{},
          QCoreApplication::translate(
              "Demo", "No demo motion found. Install Debian's assimp-testmodels package "
                      "(sudo apt-get install assimp-testmodels) or open your own BVH files.")};
}

}  // namespace chaoreo
