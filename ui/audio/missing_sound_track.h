#pragma once
// A sound track whose file went missing after the project opened silent (docs/music.md): the
// dancer points it at the file wherever it is now, keeping everything the project knows of
// the music — its beats, the offset, the "1", a typed or tapped tempo — unlike Open Sound
// Track, which finds the beats again from scratch. One undoable edit; the waveform is decoded
// quietly once the track names a file that is there (SoundTrackLoader).

#include <QString>
#include <filesystem>
#include <optional>

class QWidget;

namespace chaoreo {

class Document;

// The track's file when the project has a track and its file is not there; nullopt otherwise.
std::optional<std::filesystem::path> missingSoundTrackFile(const Document& document);

struct SoundTrackRelocation {
  bool relocated = false;
  // For the user: the new file (and how its length differs from the track's, if it does), or
  // why nothing changed (not a sound file, no track).
  QString message;
};

// Points the document's track at `path` (one undo step, "Relocate Sound Track"). Refuses,
// changing nothing, a file that is not sound this system reads, or when there is no track.
SoundTrackRelocation relocateSoundTrackFile(Document& document, const QString& path);

// The folder a file dialog looking for `missing` starts in: its own folder or the nearest
// one above it that still exists.
QString searchFolderFor(const std::filesystem::path& missing);

}  // namespace chaoreo
