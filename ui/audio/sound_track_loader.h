#pragma once
// Reads sound files for the Document off the GUI thread. Opening a new sound track (File >
// Open Sound Track, a dropped file, --audio) decodes it, finds its beats with aubio and builds
// its waveform in a BackgroundTask (progress, Cancel), then pushes one SetSoundTrackCommand.
// A track that arrives without a waveform (a project opened, an undo of a removal whose file
// was missing) gets its waveform decoded quietly in the background: its beats are in the
// project already.

#include <QObject>
#include <QString>
#include <filesystem>
#include <functional>
#include <memory>

class QWidget;

namespace chaoreo {

class BackgroundTask;
class Document;

class SoundTrackLoader : public QObject {
  Q_OBJECT

 public:
  SoundTrackLoader(Document* document, QWidget* dialogParent);
  ~SoundTrackLoader() override;

  // The open-file dialog's filter, and whether a dropped file is one we read (by extension).
  static QString fileFilter();
  static bool isSoundFile(const QString& path);

  // Asks for a file and opens it.
  void openDialog();
  // Decodes, tracks and pushes the command; errors go to showError (a dialog by default).
  void open(const QString& path);
  bool isBusy() const;
  // Runs the event loop until the open and any waveform decoding are done (tests, scripts).
  void waitUntilIdle();

  // Error dialogs; tests replace it.
  std::function<void(const QString& title, const QString& message)> showError;

 signals:
  void statusMessage(const QString& message);

 private:
  void decodeMissingWaveform();

  Document* document_;
  QWidget* dialogParent_;
  std::unique_ptr<BackgroundTask> task_;
  int waveformJobs_ = 0;  // quiet waveform decodes in flight
  // The file last decoded quietly (or being decoded): tried once, not on every timing change.
  std::filesystem::path triedPath_;
};

}  // namespace chaoreo
