// Issue 18: "vocabulary thumbnails are tiny". A state's picture is framed on the turned limb,
// drawn from the front and the side, and big enough to tell states apart; the editor shows
// them at Medium (96 px) unless the dancer picks another size.

#include "ui/vocabulary/posture_thumbnail.h"

#include <QComboBox>
#include <QImage>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTest>
#include <cmath>

#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "ui/document/document.h"
#include "ui/vocabulary/vocabulary_dock.h"

using namespace chaoreo;

namespace {

// The bounding box of the turned limb's pixels in `pane` of `image`.
QRect litBox(const QImage& image, const QRect& pane) {
  const QColor lit = turnedLimbColor();
  int left = pane.right(), right = pane.left(), top = pane.bottom(), bottom = pane.top();
  for (int y = pane.top(); y <= pane.bottom(); ++y) {
    for (int x = pane.left(); x <= pane.right(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - lit.red()) + std::abs(c.green() - lit.green()) +
              std::abs(c.blue() - lit.blue()) >
          40)
        continue;
      left = std::min(left, x);
      right = std::max(right, x);
      top = std::min(top, y);
      bottom = std::max(bottom, y);
    }
  }
  return right >= left ? QRect(QPoint(left, top), QPoint(right, bottom)) : QRect();
}

int jointNamed(const Skeleton& skeleton, const std::string& name) {
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    if (skeleton.joints[static_cast<std::size_t>(j)].name == name) return j;
  }
  return -1;
}

}  // namespace

class PostureThumbnailTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  // A forearm's state: at the old whole-body framing the lit forearm and hand were about a
  // seventh of the picture; framed on the limb they fill most of each view.
  void aLimbFillsItsViewsFromTheFrontAndTheSide() {
    const Clip clip = loadBvh(testing::corpusFile("cmu-salsa-beemsoft/60_01_scaled.bvh"));
    const int forearm = jointNamed(clip.skeleton, "lForeArm");
    QVERIFY(forearm >= 0);
    // Bent 80 degrees about an axis across the body: seen from the front and the side.
    const Eigen::Quaterniond bend(
        Eigen::AngleAxisd(80.0 * M_PI / 180.0, Eigen::Vector3d(0.0, 0.6, 0.8).normalized()));
    const int height = 96;
    const QImage image = postureThumbnail(clip.skeleton, forearm, bend, height).toImage();
    QCOMPARE(image.size(), QSize(2 * height, height));
    const QRect front = litBox(image, QRect(0, 0, height, height));
    const QRect side = litBox(image, QRect(height, 0, height, height));
    QVERIFY2(!front.isEmpty() && !side.isEmpty(), "the turned limb is drawn in both views");
    const int frontSize = std::max(front.width(), front.height());
    const int sideSize = std::max(side.width(), side.height());
    QVERIFY2(frontSize >= height / 3, qPrintable(QString("front limb %1 px").arg(frontSize)));
    QVERIFY2(sideSize >= height / 4, qPrintable(QString("side limb %1 px").arg(sideSize)));
    // Another state of the joint looks different.
    const Eigen::Quaterniond other(
        Eigen::AngleAxisd(-10.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
    QVERIFY(postureThumbnail(clip.skeleton, forearm, other, height).toImage() != image);
  }

  void theEditorShowsMediumPicturesAndTheDancerMayPickAnother() {
    Document document;
    VocabularyDock dock(&document, nullptr);
    QCOMPARE(dock.pictureHeight(), 96);
    dock.pictureSizeBox()->setCurrentIndex(2);
    QCOMPARE(dock.pictureHeight(), 160);
  }
};

CHAOREO_GUI_TEST_MAIN(PostureThumbnailTest)
#include "posture_thumbnail_test.moc"
