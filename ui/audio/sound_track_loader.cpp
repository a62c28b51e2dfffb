#include "ui/audio/sound_track_loader.h"

#include <QCoreApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMessageBox>
#include <QtConcurrent/QtConcurrentRun>
#include <filesystem>

#include "core/audio/audio_decoder.h"
#include "core/audio/beat_tracking.h"
#include "ui/commands/set_sound_track_command.h"
#include "ui/document/document.h"
#include "ui/workflow/background_task.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;

struct WaveformResult {
  fs::path path;
  std::shared_ptr<const WaveformSummary> waveform;
  QString error;
};

}  // namespace

SoundTrackLoader::SoundTrackLoader(Document* document, QWidget* dialogParent)
    : QObject(dialogParent), document_(document), dialogParent_(dialogParent) {
  showError = [this](const QString& title, const QString& message) {
    QMessageBox::warning(dialogParent_, title, message);
  };
  connect(document_, &Document::soundTrackChanged, this, &SoundTrackLoader::decodeMissingWaveform);
}

SoundTrackLoader::~SoundTrackLoader() = default;

QString SoundTrackLoader::fileFilter() {
  return tr("Sound (*.wav *.flac *.ogg *.oga *.opus *.mp3 *.aif *.aiff);;All files (*)");
}

bool SoundTrackLoader::isSoundFile(const QString& path) {
  static const QStringList kSuffixes{"wav", "flac", "ogg", "oga", "opus", "mp3", "aif", "aiff"};
  return kSuffixes.contains(QFileInfo(path).suffix().toLower());
}

bool SoundTrackLoader::isBusy() const {
  return (task_ && task_->isRunning()) || waveformJobs_ > 0;
}

void SoundTrackLoader::waitUntilIdle() {
  while (isBusy()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
}

void SoundTrackLoader::openDialog() {
  const QString path =
      QFileDialog::getOpenFileName(dialogParent_, tr("Open Sound Track"), {}, fileFilter());
  if (!path.isEmpty()) open(path);
}

void SoundTrackLoader::open(const QString& path) {
  if (task_ && task_->isRunning()) {
    emit statusMessage(tr("Still reading the previous sound track; try again in a moment"));
    return;
  }
  const fs::path file = fs::absolute(path.toStdString());
  auto track = std::make_shared<SoundTrack>();
  task_ = std::make_unique<BackgroundTask>(
      dialogParent_, tr("Reading %1").arg(QFileInfo(path).fileName()),
      [file, track](const Progress& progress) {
        const DecodedAudio audio = decodeAudioFile(file, progress);
        track->waveform = std::make_shared<const WaveformSummary>(
            WaveformSummary::build(audio.samples, audio.sampleRate, progress));
        const BeatAnalysis beats = trackBeats(audio.samples, audio.sampleRate, {}, progress);
        ProjectSoundTrack& saved = track->saved;
        saved.path = file;
        saved.offsetSeconds = 0.0;  // the music starts with the dance; drag the "1" to move it
        saved.oneBeat = 0;
        saved.beats = beats.beatTimes;
        saved.tempoBpm = beats.tempoBpm;
        saved.beatSource = "detected";
        saved.durationSeconds = audio.durationSeconds();
      });
  connect(task_.get(), &BackgroundTask::finished, this,
          [this, track, path](bool cancelled, const QString& error) {
            if (cancelled) {
              emit statusMessage(tr("Opening the sound track was cancelled"));
            } else if (!error.isEmpty()) {
              emit statusMessage(tr("Could not open the sound track: %1").arg(error));
              if (showError) showError(tr("Could Not Open the Sound Track"), error);
            } else {
              const std::size_t beats = track->saved.beats.size();
              document_->undoStack()->push(new SetSoundTrackCommand(document_, *track));
              emit statusMessage(tr("Sound track %1: %2 s, %3 beats at %4 bpm")
                                     .arg(QFileInfo(path).fileName())
                                     .arg(track->saved.durationSeconds, 0, 'f', 1)
                                     .arg(beats)
                                     .arg(track->saved.tempoBpm, 0, 'f', 1));
            }
          });
  task_->start();
}

void SoundTrackLoader::decodeMissingWaveform() {
  const SoundTrack* track = document_->soundTrack();
  if (!track || track->waveform || track->saved.path == triedPath_ ||
      !fs::is_regular_file(track->saved.path))
    return;
  const fs::path file = track->saved.path;
  triedPath_ = file;
  ++waveformJobs_;
  auto* watcher = new QFutureWatcher<WaveformResult>(this);
  connect(watcher, &QFutureWatcher<WaveformResult>::finished, this, [this, watcher] {
    const WaveformResult result = watcher->result();
    watcher->deleteLater();
    --waveformJobs_;
    if (!result.error.isEmpty()) {
      emit statusMessage(tr("The sound track could not be read: %1").arg(result.error));
      return;
    }
    // Kept only if the document still plays this file (setSoundTrackWaveform checks).
    document_->setSoundTrackWaveform(result.path, result.waveform);
  });
  watcher->setFuture(QtConcurrent::run([file]() -> WaveformResult {
    try {
      const DecodedAudio audio = decodeAudioFile(file);
      return {file,
              std::make_shared<const WaveformSummary>(
                  WaveformSummary::build(audio.samples, audio.sampleRate)),
              {}};
    } catch (const std::exception& e) {
      return {file, nullptr, QString::fromStdString(e.what())};
    }
  }));
}

}  // namespace chaoreo
