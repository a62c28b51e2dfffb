#include "ui/app/demo_files.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include "ui/app/installed_data.h"

namespace chaoreo {
namespace {

// The take's file name in resources/demo (see resources/demo/SOURCE.md).
constexpr const char* kDanceFile = "salsa-61_10-follow.bvh";

QStringList bvhFilesIn(const QString& folder) {
  QStringList paths;
  const QDir dir(folder);
  for (const QFileInfo& file : dir.entryInfoList({"*.bvh"}, QDir::Files, QDir::Name)) {
    paths << file.absoluteFilePath();
  }
  return paths;
}

// Real motion besides the dance: Debian's assimp-testmodels (scripts/install-deps.sh installs
// it: CMU captures and a boxing take, all small), else, only when the dance is missing, the
// shared salsa corpus (four takes, 9 MB: too slow to read for extras).
QStringList extraFiles(bool withCorpus, QString* origin) {
  const QString assimp = QStringLiteral("/usr/share/assimp/models/BVH");
  if (QStringList paths = bvhFilesIn(assimp); !paths.isEmpty()) {
    *origin = QCoreApplication::translate("Demo", "Debian's assimp-testmodels (%1)").arg(assimp);
    return paths;
  }
  if (!withCorpus) return {};
  // $CHAOREO_CORPUS or ../shared/corpus beside the working directory.
  QStringList roots;
  if (const QByteArray env = qgetenv("CHAOREO_CORPUS"); !env.isEmpty())
    roots << QString::fromLocal8Bit(env);
  roots << QDir::current().absoluteFilePath("../shared/corpus");
  for (const QString& root : roots) {
    if (QStringList paths = bvhFilesIn(root + "/cmu-salsa-beemsoft"); !paths.isEmpty()) {
      *origin = QCoreApplication::translate("Demo", "CMU salsa from %1").arg(root);
      return paths;
    }
  }
  return {};
}

}  // namespace

QStringList DemoFiles::paths() const {
  QStringList all;
  if (!dance.isEmpty()) all << dance;
  all << extras;
  return all;
}

QString bundledDemoFolder() {
  return findInstalledData(QStringLiteral(CHAOREO_DEMO_DIR_FROM_BIN),
                           QStringLiteral(CHAOREO_SOURCE_DEMO_DIR), kDanceFile);
}

DemoFiles findDemoFiles() {
  DemoFiles demo;
  if (const QString folder = bundledDemoFolder(); !folder.isEmpty())
    demo.dance = folder + "/" + kDanceFile;
  QString origin;
  demo.extras = extraFiles(demo.dance.isEmpty(), &origin);
  if (!demo.dance.isEmpty()) {
    demo.explanation =
        QCoreApplication::translate("Demo", "Demo: CMU salsa, take 61_10 (mocap.cs.cmu.edu)");
    if (!demo.extras.isEmpty()) {
      demo.explanation +=
          QCoreApplication::translate("Demo", "; extras from %1, not used for training")
              .arg(origin);
    }
  } else if (!demo.extras.isEmpty()) {
    demo.explanation = QCoreApplication::translate("Demo",
                                                   "Demo: motion captures from %1 (the "
                                                   "bundled dance take is not installed)")
                           .arg(origin);
  } else {
    demo.explanation =
        QCoreApplication::translate(
            "Demo",
            "No demo motion found: the bundled dance (share/chaoreo/demo/%1) is not installed. "
            "Install Debian's assimp-testmodels package (sudo apt-get install assimp-testmodels) "
            "or "
            "open your own BVH files.")
            .arg(kDanceFile);
  }
  return demo;
}

}  // namespace chaoreo
