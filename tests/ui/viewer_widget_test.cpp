// A picked joint's label in the viewer: its name, and with a grammar model its vocabulary state
// at the shown frame (the vocabulary's nearest state) and the angle to that state.
#include "ui/viewer/viewer_widget.h"

#include <QTest>
#include <cmath>
#include <memory>

#include "core/grammar/training_job.h"
#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "ui/document/document.h"
#include "ui/viewer/joint_state_label.h"
#include "ui/viewer/scene_builder.h"

using namespace chaoreo;

class ViewerWidgetTest : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<const Clip> clip_;
  std::shared_ptr<const GrammarModel> model_;  // lForeArm masked out
  int rForeArm_ = -1;
  int lForeArm_ = -1;

  // "state N of K (D° from its centroid)" as the label must say it for `frame`.
  QString expectedState(int frame) const {
    const int joint = *model_->skeleton().findJoint("rForeArm");
    const Snap snap = model_->vocabulary(joint).snap(clip_->motion.rotation(rForeArm_, frame));
    return QString("rForeArm — state %1 of %2 (%3° from its centroid)")
        .arg(snap.state)
        .arg(model_->stateCount(joint))
        .arg(snap.angle * 180.0 / M_PI, 0, 'f', 1);
  }

  void showTake(Document& document) const {
    document.addClip(makeLoadedClip(Clip(*clip_)));
    document.setActiveClip(0);
  }

  // A 640×400 viewer on screen that has drawn its first frame.
  static bool showAndDraw(ViewerWidget& viewer) {
    viewer.resize(640, 400);
    viewer.show();
    return QTest::qWaitForWindowExposed(&viewer) &&
           QTest::qWaitFor([&] { return viewer.paintCount() > 0; }, 5000);
  }

 private slots:
  void initTestCase() {
    const Clip take = loadBvh(testing::corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh"));
    clip_ = std::make_shared<const Clip>(take);
    rForeArm_ = *take.skeleton.findJoint("rForeArm");
    lForeArm_ = *take.skeleton.findJoint("lForeArm");
    // A small model trained on part of the take, so the test stays fast.
    const Corpus corpus({sliceClip(take, 0, 400)});
    TrainingOptions options;
    options.vocabulary.maxStates = 24;
    options.maskedJoints = {"lForeArm"};
    model_ = std::make_shared<const GrammarModel>(TrainingJob{&corpus, options, {}}.run().model);
    QVERIFY(model_->stateCount(*model_->skeleton().findJoint("rForeArm")) > 1);
  }

  void labelIsTheNameWithoutAModel() {
    QCOMPARE(jointStateLabel(*clip_, rForeArm_, 10, nullptr), QString("rForeArm"));
    QCOMPARE(jointStateLabel(*clip_, -1, 10, nullptr), QString());
  }

  void labelShowsTheVocabularyStateAtTheFrame() {
    // Frames the model never saw are quantized too: the label follows the shown frame.
    for (int frame : {0, 250, 900}) {
      QCOMPARE(jointStateLabel(*clip_, rForeArm_, frame, model_.get()), expectedState(frame));
    }
    // The arm moves, so over the take the label names more than one state.
    QSet<QString> labels;
    for (int frame = 0; frame < clip_->motion.frameCount(); frame += 50) {
      labels.insert(jointStateLabel(*clip_, rForeArm_, frame, model_.get()));
    }
    QVERIFY(labels.size() > 1);
  }

  void unmodelledJointsSaySo() {
    QCOMPARE(jointStateLabel(*clip_, lForeArm_, 0, model_.get()),
             QString("lForeArm — not modelled"));
    Clip renamed = *clip_;
    renamed.skeleton.joints[static_cast<std::size_t>(rForeArm_)].name = "rLowerArm";
    QCOMPARE(jointStateLabel(renamed, rForeArm_, 0, model_.get()),
             QString("rLowerArm — not in the model's skeleton"));
  }

  void viewerLabelsThePickedJointWithTheModelsState() {
    Document document;
    showTake(document);
    ViewerWidget viewer(&document);
    QVERIFY(showAndDraw(viewer));

    document.setCurrentFrame(250);
    viewer.select({0, rForeArm_});
    QCOMPARE(viewer.selectionLabel(), QString("rForeArm"));
    const int before = viewer.paintCount();
    viewer.setGrammarModel(model_);
    QCOMPARE(viewer.selectionLabel(), expectedState(250));
    QVERIFY(QTest::qWaitFor([&] { return viewer.paintCount() > before; }, 5000));  // redrawn

    // Scrubbing changes the state shown; clearing the model goes back to the name.
    document.setCurrentFrame(900);
    QCOMPARE(viewer.selectionLabel(), expectedState(900));
    viewer.setGrammarModel(nullptr);
    QCOMPARE(viewer.selectionLabel(), QString("rForeArm"));
    viewer.select({});
    QCOMPARE(viewer.selectionLabel(), QString());
  }

  void eachFrameChangeIsDrawnOnce() {
    // Qt 6.4 paints on every UpdateRequest: an extra request per frame drew every frame twice
    // and halved the playback rate under llvmpipe.
    Document document;
    showTake(document);
    ViewerWidget viewer(&document);
    QVERIFY(showAndDraw(viewer));
    QTest::qWait(100);  // let the paints of showing the window settle
    // After each frame's paint, wait past the platform's 5 ms update timer: a duplicate
    // request would paint again in that time. The X server may send a stray expose under
    // load, so up to two unasked paints in ten frames are tolerated; the doubling was ten.
    constexpr int kFrames = 10;
    int repaints = 0;
    for (int i = 1; i <= kFrames; ++i) {
      const int before = viewer.paintCount();
      document.setCurrentFrame(i);
      QVERIFY(QTest::qWaitFor([&] { return viewer.paintCount() > before; }, 5000));
      const int drawn = viewer.paintCount();
      QTest::qWait(40);
      repaints += viewer.paintCount() - drawn;
    }
    QVERIFY2(repaints <= 2, qPrintable(QString("%1 frames painted again").arg(repaints)));
    // And the last drawn picture is the current frame's.
    const RenderScene current = buildScene(document, viewer.options());
    QCOMPARE(viewer.lastDrawnScene().characters.at(0).pose.joints.at(0),
             current.characters.at(0).pose.joints.at(0));
  }

  void grabShowsTheDrawnCharacter() {
    Document document;
    showTake(document);
    ViewerWidget viewer(&document);
    QVERIFY(showAndDraw(viewer));
    const QImage image = viewer.grabFramebuffer();
    QCOMPARE(image.size(), QSize(640, 400));
    // The hip projects onto orange body pixels, not the grey stage.
    const glm::vec3 hip = viewer.camera().project(
        viewer.lastDrawnScene().characters.at(0).pose.joints.at(0), {640, 400});
    bool orange = false;
    for (int dy = -4; dy <= 4 && !orange; ++dy) {
      for (int dx = -4; dx <= 4 && !orange; ++dx) {
        const QColor c =
            image.pixelColor(static_cast<int>(hip.x) + dx, static_cast<int>(hip.y) + dy);
        orange = c.red() > c.blue() + 40;
      }
    }
    QVERIFY(orange);
    // A window grab (how screenshots are made) shows the same picture as the framebuffer.
    const QImage grabbed = viewer.grab().toImage().convertToFormat(image.format());
    QCOMPARE(grabbed.size(), image.size());
    QCOMPARE(grabbed.pixelColor(static_cast<int>(hip.x), static_cast<int>(hip.y)),
             image.pixelColor(static_cast<int>(hip.x), static_cast<int>(hip.y)));
  }
};

CHAOREO_GUI_TEST_MAIN(ViewerWidgetTest)
#include "viewer_widget_test.moc"
