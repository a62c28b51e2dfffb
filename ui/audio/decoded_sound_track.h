#pragma once
// The document's sound track decoded in full (mono float), for what needs the samples
// themselves rather than the streaming player: scrub snippets and playback at another speed
// with the pitch kept (docs/music.md). Decoded off the GUI thread on first request, not
// before (an editor that never scrubs or changes speed never holds the song in memory);
// dropped when the track's file changes.

#include <QObject>
#include <filesystem>
#include <memory>

#include "core/audio/decoded_audio.h"

namespace chaoreo {

class Document;

class DecodedSoundTrack : public QObject {
  Q_OBJECT

 public:
  explicit DecodedSoundTrack(Document* document, QObject* parent = nullptr);

  // The current track's samples, or null (not requested, still decoding, no track, missing
  // or unreadable file).
  std::shared_ptr<const DecodedAudio> audio() const { return audio_; }
  // Starts decoding the current track's file if it is not decoded or decoding yet.
  void request();
  bool isDecoding() const { return decoding_; }
  // Runs the event loop until the decode in flight is done (tests).
  void waitUntilDecoded();

 signals:
  void decoded();

 private:
  void trackChanged();

  Document* document_;
  std::filesystem::path path_;  // the file audio_ (or the decode in flight) is of
  std::shared_ptr<const DecodedAudio> audio_;
  bool decoding_ = false;
  int generation_ = 0;  // a decode of an older track arriving late is dropped
};

}  // namespace chaoreo
