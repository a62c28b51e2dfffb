#include "ui/audio/missing_sound_track.h"

#include <QCoreApplication>

#include "core/audio/audio_decoder.h"
#include "core/project/sound_track_relocation.h"
#include "ui/commands/set_sound_track_command.h"
#include "ui/document/document.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;

QString tr(const char* text) {
  return QCoreApplication::translate("MissingSoundTrack", text);
}

}  // namespace

std::optional<fs::path> missingSoundTrackFile(const Document& document) {
  const SoundTrack* track = document.soundTrack();
  std::error_code error;
  if (!track || fs::is_regular_file(track->saved.path, error)) return std::nullopt;
  return track->saved.path;
}

SoundTrackRelocation relocateSoundTrackFile(Document& document, const QString& path) {
  const SoundTrack* current = document.soundTrack();
  if (!current) return {false, tr("The project has no sound track to relocate.")};
  const fs::path file = fs::absolute(path.toStdString());
  double seconds = 0.0;
  try {
    seconds = probeAudioFile(file).durationSeconds();  // the header only: quick
  } catch (const std::exception& e) {
    return {false, QString::fromStdString(e.what())};
  }
  SoundTrack moved{current->saved, nullptr};
  moved.saved.path = file;
  const auto mismatch = relocatedSoundTrackMismatch(current->saved, seconds);
  if (seconds > 0.0) moved.saved.durationSeconds = seconds;  // the file the track now plays
  auto* command = new SetSoundTrackCommand(&document, std::move(moved));
  command->setText(
      tr("Relocate Sound Track to \"%1\"").arg(QString::fromStdString(file.filename().string())));
  document.undoStack()->push(command);
  const QString where = QString::fromStdString(file.string());
  return {true,
          mismatch ? tr("Sound track now %1, but %2.").arg(where, QString::fromStdString(*mismatch))
                   : tr("Sound track now %1; its beats, offset and \"1\" are kept.").arg(where)};
}

QString searchFolderFor(const fs::path& missing) {
  std::error_code error;
  for (fs::path folder = missing.parent_path(); !folder.empty(); folder = folder.parent_path()) {
    if (fs::is_directory(folder, error)) return QString::fromStdString(folder.string());
    if (folder == folder.parent_path()) break;
  }
  return {};
}

}  // namespace chaoreo
