// Opening a BVH file cut inside its motion block (issue 18: it was refused whole): the editor
// asks whether to open its complete frames, saying where the file ends, and opens them, or
// nothing, as the user answers.
#include <QAbstractButton>
#include <QFile>
#include <QMessageBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <string>

#include "core/io/text_file.h"
#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/main_window.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

namespace {

// A salsa take declaring all its frames, cut 40 % into a row after its first 200 frames.
QString writeCutTake(const QTemporaryDir& dir, int* declared, int* cutLine = nullptr) {
  const std::string whole = readWholeFile(corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh"));
  const std::size_t rows = whole.find('\n', whole.find("Frame Time:")) + 1;
  std::size_t at = rows;
  for (int f = 0; f < 200; ++f) at = whole.find('\n', at) + 1;
  const std::size_t rowLength = whole.find('\n', at) - at;
  const std::size_t frames = whole.find("Frames:");
  *declared = std::stoi(whole.substr(frames + 7, 20));
  if (cutLine) *cutLine = static_cast<int>(std::count(whole.begin(), whole.begin() + at, '\n')) + 1;
  const QString path = dir.filePath("cut take.bvh");
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return {};
  const std::string cut = whole.substr(0, at + rowLength * 4 / 10);
  file.write(cut.data(), static_cast<qint64>(cut.size()));
  return path;
}

// The question, once the loader has read the file and finished its batch (nullptr if none
// came).
QMessageBox* cutQuestion(MainWindow& window) {
  QMessageBox* box = nullptr;
  const bool came = QTest::qWaitFor(
      [&] {
        box = window.findChild<QMessageBox*>("CutShortDialog");
        return box && !window.loader()->isBusy();
      },
      30000);
  QCoreApplication::processEvents();
  return came ? box : nullptr;
}

}  // namespace

class CutFileOpenTest : public QObject {
  Q_OBJECT

 private slots:
  void theCompleteFramesOpenWhenTheUserSaysSo() {
    QTemporaryDir dir;
    int declared = 0;
    int line = 0;
    const QString cut = writeCutTake(dir, &declared, &line);
    QVERIFY(!cut.isEmpty());
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window));
    window.openFiles({cut});
    QMessageBox* box = cutQuestion(window);
    QVERIFY2(box, "no question about the cut file (refused whole?)");
    QVERIFY(box->isVisible());
    QVERIFY2(box->text().contains("cut take.bvh") && box->text().contains("200 complete frames"),
             qPrintable(box->text()));
    // The reader's words: the file and line of the cut, the frames kept of those declared.
    const QString said = box->informativeText();
    QVERIFY2(said.contains(QString("cut take.bvh:%1: ").arg(line)), qPrintable(said));
    QVERIFY2(said.contains(QString("kept the 200 complete frames of %1 declared").arg(declared)),
             qPrintable(said));
    QCOMPARE(window.document()->clipCount(), 0);  // nothing opened before the answer
    auto* open = box->findChild<QAbstractButton*>("OpenCompleteFramesButton");
    QVERIFY(open);
    open->click();
    QTRY_COMPARE_WITH_TIMEOUT(window.document()->clipCount(), 1, 5000);
    QCOMPARE(window.document()->activeClip()->clip->motion.frameCount(), 200);
  }

  void nothingOpensWhenTheUserDeclines() {
    QTemporaryDir dir;
    int declared = 0;
    const QString cut = writeCutTake(dir, &declared);
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window));
    window.openFiles({cut});
    QMessageBox* box = cutQuestion(window);
    QVERIFY(box);
    box->button(QMessageBox::Cancel)->click();
    QTRY_VERIFY_WITH_TIMEOUT(window.statusBar()->currentMessage().contains("Did not open"), 5000);
    QCOMPARE(window.document()->clipCount(), 0);
  }
};

CHAOREO_GUI_TEST_MAIN(CutFileOpenTest)
#include "cut_file_open_test.moc"
