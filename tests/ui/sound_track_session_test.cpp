// The project's sound track through the editor's load and save (ui/document/project_session):
// an editor save keeps it, a moved project finds it, a missing file leaves the project open
// with its beats and says which file, and the file can be found again from the timeline once
// the project is open. The clip's markers and play range survive save and reopen too.
#include <QTemporaryDir>
#include <QTest>
#include <filesystem>
#include <fstream>

#include "core/io/bvh_import.h"
#include "core/project/project_file.h"
#include "tests/support/corpus.h"
#include "tests/support/sound_files.h"
#include "tests/support/synthetic_music.h"
#include "tests/ui/gui_test_main.h"
#include "ui/audio/sound_track_loader.h"
#include "ui/document/document.h"
#include "ui/document/project_session.h"
#include "ui/timeline/timeline_ruler.h"

using namespace chaoreo;
namespace fs = std::filesystem;

namespace {

// A project of one corpus clip with a 6 s click track at 120 bpm beside it.
ProjectSoundTrack writeProject(const fs::path& folder, const fs::path& projectFile) {
  const fs::path bvh = testing::corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh");
  const Clip clip = loadBvh(bvh);
  const test::SynthTrack music = test::synthesizeTrack({.name = "click", .bpm = 120, .seconds = 6});
  const fs::path wav = test::writeSoundFile(folder / "song.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16,
                                            music.spec.sampleRate, 1, music.samples);
  Project project;
  project.clips.push_back(
      {clip.name, bvh, true, clip.motion.frameCount(), clip.skeleton.jointCount(), 0.0, {}, {}, {}});
  ProjectSoundTrack track;
  track.path = wav;
  track.offsetSeconds = 0.25;
  track.oneBeat = 2;
  track.beats = music.beatTimes;
  track.tempoBpm = 120.0;
  track.durationSeconds = 6.0;
  project.soundTrack = track;
  saveProject(projectFile, project);
  return loadProject(projectFile).soundTrack.value();
}

// The session's questions answered by the test, not dialogs.
void answerPrompts(ProjectSession& session, QString soundTrackAnswer, QStringList* errors) {
  session.prompts().locateClip = [](const MissingClip&) { return QString(); };
  session.prompts().offerRecovery = [](const RecoveryCandidate&) { return false; };
  session.prompts().showError = [errors](const QString& title, const QString& message) {
    errors->append(title + ": " + message);
  };
  session.prompts().locateSoundTrack = [soundTrackAnswer](const fs::path&) {
    return soundTrackAnswer;
  };
}

}  // namespace

class SoundTrackSessionTest : public QObject {
  Q_OBJECT

 private slots:
  void editorSaveKeepsTheSoundTrack() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    const ProjectSoundTrack written = writeProject(folder, folder / "dance.chaoreo");

    Document document;
    ProjectSession session(&document, nullptr);
    session.setAutosaveInterval(0);
    QStringList errors;
    answerPrompts(session, {}, &errors);
    QVERIFY(session.open(QString::fromStdString((folder / "dance.chaoreo").string())));
    QVERIFY2(errors.isEmpty(), qPrintable(errors.join('\n')));
    QVERIFY(document.soundTrack());
    QCOMPARE(document.soundTrack()->saved, written);
    QVERIFY(!document.isModified());

    const fs::path resaved = folder / "resaved.chaoreo";
    QVERIFY(session.save(QString::fromStdString(resaved.string())));
    const Project reread = loadProject(resaved);
    QVERIFY2(reread.soundTrack.has_value(), "the editor's save dropped the sound track");
    QCOMPARE(*reread.soundTrack, written);

    // Reopened, the document has it again.
    Document again;
    ProjectSession reopen(&again, nullptr);
    reopen.setAutosaveInterval(0);
    answerPrompts(reopen, {}, &errors);
    QVERIFY(reopen.open(QString::fromStdString(resaved.string())));
    QVERIFY(again.soundTrack());
    QCOMPARE(again.soundTrack()->saved.offsetSeconds, 0.25);
    QCOMPARE(again.soundTrack()->saved.oneBeat, 2);
    QCOMPARE(again.soundTrack()->saved.beats, written.beats);
  }

  void editorSaveKeepsMarkersAndPlayRange() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    writeProject(folder, folder / "dance.chaoreo");

    Document document;
    ProjectSession session(&document, nullptr);
    session.setAutosaveInterval(0);
    QStringList errors;
    answerPrompts(session, {}, &errors);
    QVERIFY(session.open(QString::fromStdString((folder / "dance.chaoreo").string())));
    QVERIFY2(errors.isEmpty(), qPrintable(errors.join('\n')));
    QVERIFY(document.markers().empty());
    QCOMPARE(document.playRange(), (PlayRange{0, document.frameCount() - 1}));
    QVERIFY(document.frameCount() > 200);
    document.insertMarker({150, "dip"});
    document.insertMarker({12, "turn"});
    document.setPlayRange({40, 190});

    const fs::path resaved = folder / "marked.chaoreo";
    QVERIFY(session.save(QString::fromStdString(resaved.string())));
    const Project reread = loadProject(resaved);
    QCOMPARE(reread.clips.at(0).markers.size(), std::size_t{2});
    QVERIFY2(reread.clips.at(0).playRange.has_value(), "the editor's save dropped the play range");

    Document again;
    ProjectSession reopen(&again, nullptr);
    reopen.setAutosaveInterval(0);
    answerPrompts(reopen, {}, &errors);
    QVERIFY(reopen.open(QString::fromStdString(resaved.string())));
    QVERIFY2(errors.isEmpty(), qPrintable(errors.join('\n')));
    const std::vector<TimelineMarker> expected = {{12, "turn"}, {150, "dip"}};
    QVERIFY2(again.markers() == expected, "the reopened clip lost its markers");
    QCOMPARE(again.playRange(), (PlayRange{40, 190}));
    QVERIFY(!again.isModified());
  }

  void aMovedProjectFolderFindsItsMusic() {
    QTemporaryDir dir;
    const fs::path folder = fs::path(dir.path().toStdString()) / "before";
    fs::create_directories(folder);
    writeProject(folder, folder / "dance.chaoreo");
    const fs::path moved = fs::path(dir.path().toStdString()) / "after";
    fs::rename(folder, moved);

    Document document;
    ProjectSession session(&document, nullptr);
    session.setAutosaveInterval(0);
    QStringList errors;
    answerPrompts(session, {}, &errors);
    QVERIFY(session.open(QString::fromStdString((moved / "dance.chaoreo").string())));
    QVERIFY(document.soundTrack());
    QCOMPARE(document.soundTrack()->saved.path, moved / "song.wav");
  }

  void aMissingFileOpensSilentAndSaysWhich() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    const ProjectSoundTrack written = writeProject(folder, folder / "dance.chaoreo");
    fs::remove(folder / "song.wav");

    Document document;
    ProjectSession session(&document, nullptr);
    session.setAutosaveInterval(0);
    QStringList errors;
    QStringList status;
    connect(&session, &ProjectSession::statusMessage, this,
            [&status](const QString& message) { status << message; });
    answerPrompts(session, {}, &errors);
    QVERIFY(session.open(QString::fromStdString((folder / "dance.chaoreo").string())));
    QVERIFY2(errors.isEmpty(), qPrintable(errors.join('\n')));
    QCOMPARE(document.clipCount(), 1);
    QVERIFY(document.soundTrack());
    QCOMPARE(document.soundTrack()->saved.beats, written.beats);
    QVERIFY(!document.soundTrack()->waveform);
    QVERIFY2(status.join('\n').contains(QString::fromStdString((folder / "song.wav").string())),
             qPrintable(status.join('\n')));

    // Saved again, the project still names the file, so a later open can find it.
    const fs::path resaved = folder / "resaved.chaoreo";
    QVERIFY(session.save(QString::fromStdString(resaved.string())));
    QCOMPARE(loadProject(resaved).soundTrack->path, written.path);
  }

  void aMissingFileCanBeRelocated() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    writeProject(folder, folder / "dance.chaoreo");
    fs::create_directories(folder / "music");
    fs::rename(folder / "song.wav", folder / "music" / "renamed.wav");

    Document document;
    ProjectSession session(&document, nullptr);
    session.setAutosaveInterval(0);
    QStringList errors;
    answerPrompts(session, QString::fromStdString((folder / "music" / "renamed.wav").string()),
                  &errors);
    QVERIFY(session.open(QString::fromStdString((folder / "dance.chaoreo").string())));
    QVERIFY(document.soundTrack());
    QCOMPARE(document.soundTrack()->saved.path, folder / "music" / "renamed.wav");
    QVERIFY(document.isModified());  // the new path is not saved yet
  }

  // Opened silent (the question at open ignored), the track is found later from the timeline:
  // a double-click on the waveform row asks where the file is, in the nearest folder that
  // still exists; the beats, offset and "1" stay (unlike Open Sound Track, which finds the
  // beats again), the waveform follows, and undo points back at the missing file.
  void aMissingFileCanBeFoundAfterOpening() {
    QTemporaryDir dir;
    const fs::path folder = dir.path().toStdString();
    const ProjectSoundTrack written = writeProject(folder, folder / "dance.chaoreo");
    fs::create_directories(folder / "music");
    const fs::path moved = folder / "music" / "renamed.wav";
    fs::rename(folder / "song.wav", moved);

    Document document;
    ProjectSession session(&document, nullptr);
    session.setAutosaveInterval(0);
    SoundTrackLoader loader(&document, nullptr);
    QStringList errors;
    answerPrompts(session, {}, &errors);
    QVERIFY(session.open(QString::fromStdString((folder / "dance.chaoreo").string())));
    QVERIFY(document.soundTrack() && !document.soundTrack()->waveform);
    QVERIFY(!document.isModified());

    TimelineRuler ruler(&document);
    ruler.resize(1000, ruler.minimumSizeHint().height());
    ruler.show();
    QVERIFY(QTest::qWaitForWindowExposed(&ruler));
    QStringList asked;
    ruler.askSoundTrackFile = [&](const QString& missing, const QString& startIn) {
      asked << missing << startIn;
      return QString::fromStdString(moved.string());
    };
    QStringList reports;
    ruler.reportRelocation = [&reports](bool ok, const QString& message) {
      reports << QString(ok ? "ok: " : "refused: ") + message;
    };
    QVERIFY(!ruler.waveArea().isEmpty());
    QTest::mouseDClick(&ruler, Qt::LeftButton, {}, ruler.waveArea().center());
    QCOMPARE(asked, (QStringList{QString::fromStdString(written.path.string()),
                                 QString::fromStdString(folder.string())}));
    QCOMPARE(reports.size(), 1);
    QVERIFY2(reports.first().startsWith("ok: "), qPrintable(reports.first()));
    const ProjectSoundTrack& now = document.soundTrack()->saved;
    QCOMPARE(now.path, moved);
    QCOMPARE(now.beats, written.beats);
    QCOMPARE(now.offsetSeconds, written.offsetSeconds);
    QCOMPARE(now.oneBeat, written.oneBeat);
    QCOMPARE(document.undoStack()->count(), 1);
    QVERIFY(document.isModified());
    loader.waitUntilIdle();
    QVERIFY(document.soundTrack()->waveform);

    // Not sound: refused, nothing changes.
    const fs::path text = folder / "notes.wav";
    { std::ofstream(text) << "not samples\n"; }
    document.undoStack()->undo();
    QCOMPARE(document.soundTrack()->saved.path, written.path);
    ruler.askSoundTrackFile = [&](const QString&, const QString&) {
      return QString::fromStdString(text.string());
    };
    ruler.findMissingSoundTrack();
    QCOMPARE(reports.size(), 2);
    QVERIFY2(reports.last().startsWith("refused: ") && reports.last().contains("notes.wav"),
             qPrintable(reports.last()));
    QCOMPARE(document.soundTrack()->saved.path, written.path);
    QCOMPARE(document.undoStack()->index(), 0);
  }
};

CHAOREO_GUI_TEST_MAIN(SoundTrackSessionTest)
#include "sound_track_session_test.moc"
