// A heartbeat on the GUI thread (a QTimer every 10 ms, recording the gaps between its ticks)
// through a session on two salsa takes as a user runs it: open, train, generate, smooth 40
// transitions, accept, the autosave timer's save, save and reopen the project. A gap over
// 100 ms is a stall: the window did not repaint or answer input for that long. The stalls are
// printed with the step and the document signals that fell inside them (where they come
// from), not asserted away (timings belong in reports, not assertions; see the report this
// prints). What is asserted holds: training and smoothing let the heartbeat run while they
// work, every step gives the right result, and the reopened project is the saved one.

#include <QElapsedTimer>
#include <QMetaEnum>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <filesystem>
#include <map>
#include <vector>

#include "core/project/autosave.h"
#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "ui/document/project_session.h"
#include "ui/main_window.h"
#include "ui/workflow/workflow_controller.h"

using namespace chaoreo;

namespace {

// The heartbeat: gaps between ticks, by the step running when the gap ended.
class Heartbeat : public QObject {
 public:
  struct Stall {
    QString step;
    qint64 begin = 0;  // ms since start
    qint64 end = 0;
    QStringList marks;  // signals emitted during the stall
  };
  struct Step {
    QString name;
    int ticks = 0;
    qint64 largestGap = 0;
    qint64 ms = 0;
  };

  explicit Heartbeat(qint64 stallMs) : stallMs_(stallMs) {
    connect(&timer_, &QTimer::timeout, this, [this] { beat(); });
    timer_.setTimerType(Qt::PreciseTimer);
  }

  void startStep(const QString& name) {
    if (!timer_.isActive()) {
      clock_.start();
      timer_.start(10);
    } else {
      beat();  // the gap so far belongs to the step that made it
      steps_.back().ms = clock_.elapsed() - stepStart_;
    }
    steps_.push_back({name});
    stepStart_ = clock_.elapsed();
    last_ = stepStart_;
  }
  void stop() {
    beat();
    steps_.back().ms = clock_.elapsed() - stepStart_;
    timer_.stop();
  }
  // A named moment (a document signal), to say what a stall contained.
  void mark(const QString& what) { marks_.push_back({clock_.elapsed(), what}); }
  // Every event the application delivers while the heart beats, to find the one a stall was
  // spent in: the event after which nothing else was delivered for longest (approximate:
  // events delivered inside another's handler end its span).
  bool eventFilter(QObject* receiver, QEvent* event) override {
    if (timer_.isActive()) {
      events_.push_back({clock_.elapsed(), receiver->metaObject()->className(), event->type()});
    }
    return false;
  }

  const std::vector<Step>& steps() const { return steps_; }
  const Step& step(const QString& name) const {
    for (const Step& s : steps_) {
      if (s.name == name) return s;
    }
    qFatal("no step %s", qPrintable(name));
  }
  std::vector<Stall> stalls() const {
    std::vector<Stall> out = stalls_;
    for (Stall& stall : out) {
      for (const auto& [at, what] : marks_) {
        if (at >= stall.begin && at <= stall.end)
          stall.marks << QString("%1 @%2").arg(what).arg(at);
      }
      // The longest quiet stretch inside the stall: between two things that happened (an
      // event delivered, a mark), nothing else was: that is where the time went.
      std::vector<std::pair<qint64, QString>> timeline;
      const QMetaEnum types = QMetaEnum::fromType<QEvent::Type>();
      for (const Event& e : events_) {
        if (e.at >= stall.begin && e.at <= stall.end) {
          timeline.push_back({e.at, QString("%1 to %2").arg(types.valueToKey(e.type), e.receiver)});
        }
      }
      for (const auto& [at, what] : marks_) {
        if (at >= stall.begin && at <= stall.end) timeline.push_back({at, "'" + what + "'"});
      }
      std::stable_sort(timeline.begin(), timeline.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      timeline.insert(timeline.begin(), {stall.begin, "the stall's start"});
      timeline.push_back({stall.end, "the next tick"});
      std::size_t widest = 0;
      for (std::size_t i = 1; i + 1 < timeline.size(); ++i) {
        if (timeline[i + 1].first - timeline[i].first >
            timeline[widest + 1].first - timeline[widest].first)
          widest = i;
      }
      stall.marks << QString("longest quiet: %1 ms from %2 @%3 to %4 @%5")
                         .arg(timeline[widest + 1].first - timeline[widest].first)
                         .arg(timeline[widest].second)
                         .arg(timeline[widest].first)
                         .arg(timeline[widest + 1].second)
                         .arg(timeline[widest + 1].first);
    }
    return out;
  }

 private:
  void beat() {
    const qint64 now = clock_.elapsed();
    const qint64 gap = now - last_;
    last_ = now;
    Step& step = steps_.back();
    ++step.ticks;
    step.largestGap = std::max(step.largestGap, gap);
    if (gap > stallMs_) stalls_.push_back({step.name, now - gap, now, {}});
  }

  qint64 stallMs_;
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_ = 0;
  qint64 stepStart_ = 0;
  std::vector<Step> steps_;
  std::vector<Stall> stalls_;
  std::vector<std::pair<qint64, QString>> marks_;
  struct Event {
    qint64 at;
    const char* receiver;
    QEvent::Type type;
  };
  std::vector<Event> events_;
};

QString corpusClip(const char* name) {
  return QString::fromStdString(
      testing::corpusFile(std::string("cmu-salsa-beemsoft/") + name).string());
}

}  // namespace

class HeartbeatTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  QByteArray oldState_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    oldState_ = qgetenv("XDG_STATE_HOME");
    qputenv("XDG_STATE_HOME", dir_.filePath("state").toLocal8Bit());
  }
  void cleanupTestCase() { qputenv("XDG_STATE_HOME", oldState_); }

  void twoSalsaTakesSession() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QStringList errors;
    window.project()->prompts().showError = [&errors](const QString& title, const QString& m) {
      errors << title + ": " + m;
    };
    window.project()->prompts().offerRecovery = [](const RecoveryCandidate&) { return false; };
    Document* document = window.document();
    WorkflowController* workflow = window.workflow();
    Heartbeat heart(100);
    qApp->installEventFilter(&heart);
    QObject::connect(document, &Document::clipAdded, [&heart] { heart.mark("clipAdded"); });
    QObject::connect(document, &Document::modelChanged, [&heart] { heart.mark("modelChanged"); });
    QObject::connect(document, &Document::variationsChanged,
                     [&heart] { heart.mark("variationsChanged"); });
    QObject::connect(document, &Document::variationChanged,
                     [&heart] { heart.mark("variationChanged"); });
    QObject::connect(document, &Document::previewChanged,
                     [&heart] { heart.mark("previewChanged"); });
    QObject::connect(document, &Document::cleared, [&heart] { heart.mark("cleared"); });
    QObject::connect(workflow, &WorkflowController::trainingFinished,
                     [&heart] { heart.mark("trainingFinished"); });
    QObject::connect(workflow, &WorkflowController::smoothingFinished,
                     [&heart] { heart.mark("smoothingFinished"); });

    heart.startStep("open");
    window.openFiles({corpusClip("60_01_scaled.bvh"), corpusClip("61_01_scaled.bvh")});
    heart.mark("openFiles returned");
    QTRY_VERIFY_WITH_TIMEOUT(!window.loader()->isBusy(), 30000);
    QCOMPARE(document->clipCount(), 2);
    document->setActiveClip(0);

    heart.startStep("train");
    QVERIFY(workflow->startTraining());
    heart.mark("startTraining returned");
    workflow->waitForTask();
    QVERIFY(document->model());

    heart.startStep("generate");
    QVERIFY(workflow->generateVariation());
    heart.mark("generateVariation returned");
    workflow->waitForTask();
    QCOMPARE(document->variationCount(), 1);

    heart.startStep("smooth 40");
    document->selectJarring();
    heart.mark("selectJarring returned");
    const std::vector<int> jarring = document->selectedTransitions();
    QVERIFY2(jarring.size() >= 40, qPrintable(QString::number(jarring.size())));
    // 40 spread over the variation; a fill's window smooths the ones near it too.
    std::vector<int> chosen;
    for (std::size_t i = 0; i < 40; ++i) chosen.push_back(jarring[i * jarring.size() / 40]);
    document->setSelectedTransitions(chosen);
    heart.mark("setSelectedTransitions returned");
    QSignalSpy smoothed(workflow, &WorkflowController::smoothingFinished);
    QVERIFY(workflow->startSmoothing());
    heart.mark("startSmoothing returned");
    workflow->waitForTask();
    QCOMPARE(smoothed.size(), 1);
    const std::size_t fills = document->previews().size();
    QVERIFY2(fills > 0, qPrintable(document->smoothingFailures().join("; ")));
    int longest = 0;
    for (const ProjectFill& f : document->previews()) longest = std::max(longest, f.end - f.begin);
    qInfo(
        "heartbeat: %zu jarring transitions, 40 smoothed: %zu fills (longest %d frames), %d "
        "not smoothed",
        jarring.size(), fills, longest, static_cast<int>(document->smoothingFailures().size()));

    heart.startStep("accept");
    QCOMPARE(workflow->acceptPreviews(), static_cast<int>(fills));
    heart.mark("acceptPreviews returned");
    QTest::qWait(50);  // the repaint that follows belongs here

    // The autosave timer's save, written on a pool thread while the user works on.
    heart.startStep("autosave");
    QSignalSpy status(window.project(), &ProjectSession::statusMessage);
    window.project()->setAutosaveInterval(1);
    QTRY_VERIFY_WITH_TIMEOUT(status.count() > 0, 30000);
    window.project()->setAutosaveInterval(0);
    heart.mark("autosaved");
    QCOMPARE(status.front().front().toString(), QString("Autosaved"));
    QVERIFY(std::filesystem::exists(untitledAutosavePath()));
    QTest::qWait(50);

    heart.startStep("save");
    const QString path = dir_.filePath("two-takes.chaoreo");
    QVERIFY(window.project()->save(path));
    heart.mark("save returned");
    QTest::qWait(50);

    heart.startStep("reopen");
    QVERIFY2(window.project()->open(path), qPrintable(errors.join("\n")));
    heart.mark("open returned");
    QTRY_VERIFY_WITH_TIMEOUT(!window.loader()->isBusy(), 30000);
    QTest::qWait(50);
    heart.stop();
    qApp->removeEventFilter(&heart);
    QVERIFY2(errors.isEmpty(), qPrintable(errors.join("\n")));
    QCOMPARE(document->variationCount(), 1);
    QCOMPARE(document->variation(0).variation.fills.size(), fills);
    QVERIFY(document->model());

    // The report: each step's length and largest gap, then every stall with what it held.
    for (const Heartbeat::Step& step : heart.steps()) {
      qInfo("heartbeat: %-10s %6lld ms, %4d ticks, largest gap %5lld ms", qPrintable(step.name),
            static_cast<long long>(step.ms), step.ticks, static_cast<long long>(step.largestGap));
    }
    for (const Heartbeat::Stall& stall : heart.stalls()) {
      qInfo("heartbeat: stall %5lld ms in %s [%lld, %lld] %s",
            static_cast<long long>(stall.end - stall.begin), qPrintable(stall.step),
            static_cast<long long>(stall.begin), static_cast<long long>(stall.end),
            qPrintable(stall.marks.join(", ")));
    }
    // The background steps kept the GUI thread beating while they ran.
    for (const char* background : {"train", "smooth 40"}) {
      QVERIFY2(heart.step(background).ticks > 1, background);
    }
  }
};

CHAOREO_GUI_TEST_MAIN(HeartbeatTest)
#include "heartbeat_test.moc"
