// Issue 18: "the preview does not play itself". When Smooth finds fills, the shown variation
// plays from a second before the first one; a playback already running, or a smoothing that
// found nothing, leaves the playhead alone.

#include "ui/workflow/preview_autoplay.h"

#include <QTest>
#include <QUndoStack>
#include <QWidget>

#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"
#include "tests/ui/support/fill_fixture.h"
#include "ui/commands/generate_variation_command.h"
#include "ui/document/document.h"
#include "ui/playback/playback_controller.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {
namespace {

std::shared_ptr<const Clip> danceClip() {
  return testing::shortDanceClip();
}

// A fill over frames [begin, begin + 3) holding source frame 0's posture three times.
ProjectFill fillAt(int begin) {
  return testing::postureFill(*danceClip(), begin);
}

}  // namespace

class PreviewAutoplayTest : public QObject {
  Q_OBJECT

 private slots:
  void theFirstFillPlaysFromASecondBefore() {
    QWidget window;
    Document document;
    WorkflowController workflow(&document, &window);
    PlaybackController playback(&document);
    PreviewAutoplay autoplay(&document, &workflow, &playback);
    document.addClip({danceClip(), ClipExtent{}});
    VariationParameters p;
    p.perturbation = Eigen::Vector3d(0.5, 0, 0);
    document.undoStack()->push(
        new GenerateVariationCommand(&document, generateVariation(*danceClip(), 0, p, "v")));
    const int shown = document.shownVariationClip();
    QVERIFY(shown >= 0);
    document.setActiveClip(0);  // the dancer looks at the take while Smooth runs
    document.setCurrentFrame(200);

    // Nothing found: nothing moves.
    emit workflow.smoothingFinished(0, 3);
    QVERIFY(!playback.isPlaying());
    QCOMPARE(document.currentFrame(), 200);

    document.setPreviews({fillAt(150), fillAt(80)});
    emit workflow.smoothingFinished(2, 0);
    QVERIFY(playback.isPlaying());
    QCOMPARE(document.activeClipIndex(), shown);
    const int lead =
        static_cast<int>(std::lround(PreviewAutoplay::kLeadInSeconds / document.frameTime()));
    QCOMPARE(PreviewAutoplay::leadInFrame(document), std::max(80 - lead, 0));
    QVERIFY(document.currentFrame() >= std::max(80 - lead, 0));
    QVERIFY(document.currentFrame() < 80);

    // Already playing: the dancer's playback is not interrupted.
    document.setCurrentFrame(210);
    emit workflow.smoothingFinished(2, 0);
    QVERIFY(document.currentFrame() >= 210);
    playback.pause();
  }
};

}  // namespace chaoreo

QTEST_MAIN(chaoreo::PreviewAutoplayTest)
#include "preview_autoplay_test.moc"
