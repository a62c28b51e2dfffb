// The editor's Smooth and chaoreo-cli smooth give the same frames for the same transition and
// mode (issue 13, "one smoothing path"). chaoreo-cli trains a model on three modern-dance takes,
// makes a variation of the fourth and smooths one of its jarring transitions with its defaults
// (keep the length, the natural fill length, the exemplar fill, whose corpus is the model's
// training takes). The real main window loads that model, generates the variation again from
// the same parameters, smooths the same transition with its Smooth action and accepts the
// fill: the variation it then plays must be the CLI's BVH, frame for frame. Once with the
// training takes open beside the source, once with only the variation's source open: the CLI
// reads the training takes from disk, so the editor must too (it used to fill from the source
// alone then, other frames than the CLI's).

#include <unistd.h>

#include <QStringList>
#include <QTest>
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/io/bvh_import.h"
#include "core/variation/variation_generation.h"
#include "core/variation/variation_record.h"
#include "tests/support/corpus.h"
#include "tests/support/run_command.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/document/document.h"
#include "ui/main_window.h"
#include "ui/workflow/workflow_actions.h"
#include "ui/workflow/workflow_controller.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness, runCommand
namespace fs = std::filesystem;

namespace {

// The model's takes; the variation is of the fourth, 005_02, which the model has not seen.
constexpr const char* kTrainingTakes[] = {"005_11.bvh", "005_16.bvh", "005_17.bvh"};

fs::path danceTake(const char* file) {
  return corpusFile(std::string("cmu-modern-dance-iclone/") + file);
}

std::string cli(const std::string& arguments) {
  return shellQuote(CHAOREO_CLI) + " " + arguments;
}

}  // namespace

class EditorCliSmoothingTest : public QObject {
  Q_OBJECT

 private:
  ScratchStateHome dir_;  // autosaves go there, never to the user's folder
  fs::path model_;
  VariationRecord record_;
  int transition_ = -1;  // the output frame of the transition both smooth
  Clip fromCli_;         // chaoreo-cli smooth's BVH

  fs::path file(const char* name) const { return dir_.filePath(name).toStdString(); }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    model_ = file("dance.model");
    const fs::path varied = file("varied.bvh");
    const fs::path smoothed = file("smoothed.bvh");
    std::string training;
    for (const char* take : kTrainingTakes) training += shellQuote(danceTake(take).string()) + " ";
    CommandResult r = runCommand(cli("train " + training + "-o " + shellQuote(model_.string())));
    QVERIFY2(r.exitCode == 0, r.err.c_str());
    r = runCommand(cli("vary " + shellQuote(danceTake("005_02.bvh").string()) + " -o " +
                       shellQuote(varied.string())));
    QVERIFY2(r.exitCode == 0, r.err.c_str());
    record_ = loadVariationRecord(variationSidecarPath(varied));
    // A jarring transition with room for a fill on both sides.
    const int frames = static_cast<int>(record_.order.size());
    for (const AbruptTransition& t : record_.transitions) {
      if (t.jarring && t.index > 60 && t.index + 60 < frames) {
        transition_ = t.index;
        break;
      }
    }
    QVERIFY(transition_ >= 0);
    // Smooth's defaults, as the editor has them: no mode, length or method given.
    r = runCommand(cli("smooth " + shellQuote(varied.string()) + " --model " +
                       shellQuote(model_.string()) + " --transitions " +
                       std::to_string(transition_) + " -o " + shellQuote(smoothed.string()) +
                       " --json"));
    QVERIFY2(r.exitCode == 0, r.err.c_str());
    const nlohmann::json json = nlohmann::json::parse(r.out);
    QCOMPARE(json["filled"].get<int>(), 1);
    QCOMPARE(json["fill_method"].get<std::string>(), std::string("exemplar"));
    QCOMPARE(json["exemplar_clips"].size(), std::size_t{3});  // the training takes, from disk
    fromCli_ = loadBvh(smoothed);
  }

  void editorSmoothGivesTheClisFrames_data() {
    QTest::addColumn<bool>("trainingTakesOpen");
    QTest::newRow("the training takes open") << true;
    QTest::newRow("only the variation's source open") << false;
  }

  void editorSmoothGivesTheClisFrames() {
    QFETCH(bool, trainingTakesOpen);
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window));
    QStringList takes{QString::fromStdString(danceTake("005_02.bvh").string())};
    if (trainingTakesOpen) {
      for (const char* take : kTrainingTakes)
        takes << QString::fromStdString(danceTake(take).string());
    }
    QVERIFY(openAndWait(window, takes));
    Document* document = window.document();
    QCOMPARE(document->clipCount(), static_cast<int>(takes.size()));
    int source = -1;
    for (int c = 0; c < document->clipCount(); ++c) {
      if (fs::path(document->clip(c).clip->sourcePath).filename() == "005_02.bvh") source = c;
    }
    QVERIFY(source >= 0);
    document->setActiveClip(source);
    window.workflow()->loadModelFrom(QString::fromStdString(model_.string()));
    QVERIFY(document->model() != nullptr);

    // The CLI's variation, generated again from its parameters.
    document->setVariationParameters(toVariationParameters(record_.settings));
    window.workflow()->actions().generateVariation->trigger();
    window.workflow()->waitForTask();
    QCOMPARE(document->variationCount(), 1);
    QVERIFY(document->variation(0).variation.order == record_.order);

    // The same transition, smoothed and accepted as a user does.
    document->setSelectedTransitions({transition_});
    QVERIFY(window.workflow()->actions().smooth->isEnabled());
    window.workflow()->actions().smooth->trigger();
    window.workflow()->waitForTask();
    QVERIFY2(document->previews().size() == 1,
             qPrintable(document->smoothingFailures().join("; ")));
    QCOMPARE(document->previews()[0].method, std::string("exemplar"));  // the CLI's default
    window.workflow()->actions().acceptFills->trigger();
    QCOMPARE(document->variation(0).variation.fills.size(), std::size_t{1});
    const std::shared_ptr<const Clip> fromEditor = document->playedVariation(0);
    QVERIFY(fromEditor != nullptr);

    QCOMPARE(fromEditor->motion.frameCount(), fromCli_.motion.frameCount());
    double worstAngle = 0.0;
    double worstTranslation = 0.0;
    int worstFrame = -1;
    for (int f = 0; f < fromEditor->motion.frameCount(); ++f) {
      double angle = 0.0;
      for (int j = 0; j < fromEditor->skeleton.jointCount(); ++j) {
        angle = std::max(angle, fromCli_.motion.rotation(j, f).angularDistance(
                                    fromEditor->motion.rotation(j, f)));
      }
      const double translation =
          (fromCli_.motion.translations(0)[f] - fromEditor->motion.translations(0)[f])
              .cwiseAbs()
              .maxCoeff();
      if (angle > worstAngle || translation > worstTranslation) worstFrame = f;
      worstAngle = std::max(worstAngle, angle);
      worstTranslation = std::max(worstTranslation, translation);
    }
    // The BVH keeps 6 decimals: the same frames, up to that rounding.
    const QString where = QString("worst at frame %1 (transition %2): %3 rad, %4 units")
                              .arg(worstFrame)
                              .arg(transition_)
                              .arg(worstAngle)
                              .arg(worstTranslation);
    QVERIFY2(worstAngle < 1e-5, qPrintable(where));
    QVERIFY2(worstTranslation < 1e-5, qPrintable(where));
  }
};

CHAOREO_GUI_TEST_MAIN(EditorCliSmoothingTest)
#include "editor_cli_smoothing_test.moc"
