#include "core/io/file_signature.h"

#include <array>
#include <cctype>
#include <string>

namespace chaoreo {
namespace {

struct Signature {
  std::string_view start;  // the bytes the file starts with
  std::string_view kind;
};

// Formats a user may hand a BVH reader by mistake: the clips Chaoreo reads otherwise, its
// sound and video, and what else lies about in a dancer's folders.
constexpr std::array<Signature, 16> kSignatures{{
    {"glTF", "a binary glTF (GLB) file"},
    {"Kaydara FBX Binary", "a binary FBX file"},
    {"; FBX", "an ASCII FBX file"},
    {"FBXHeaderExtension", "an ASCII FBX file"},
    {"\x89PNG", "a PNG image"},
    {"\xFF\xD8\xFF", "a JPEG image"},
    {"GIF8", "a GIF image"},
    {"%PDF", "a PDF document"},
    {"PK\x03\x04", "a ZIP archive"},
    {"\x1F\x8B", "a gzip-compressed file"},
    {"\x7F"
     "ELF",
     "a program (ELF executable)"},
    {"fLaC", "a FLAC sound file"},
    {"OggS", "an Ogg sound or video file"},
    {"ID3", "an MP3 sound file"},
    {"\x1A\x45\xDF\xA3", "a Matroska/WebM video"},
    {"BLENDER", "a Blender file"},
}};

bool startsWith(std::string_view bytes, std::string_view prefix) {
  return bytes.substr(0, prefix.size()) == prefix;
}

}  // namespace

std::string_view recognisedFileKind(std::string_view head) {
  for (const Signature& s : kSignatures) {
    if (startsWith(head, s.start)) return s.kind;
  }
  if (head.size() >= 12 && startsWith(head, "RIFF")) {
    if (head.substr(8, 4) == "WAVE") return "a WAV sound file";
    if (head.substr(8, 4) == "AVI ") return "an AVI video";
  }
  if (head.size() >= 8 && head.substr(4, 4) == "ftyp") return "an MP4/QuickTime file";
  // Text formats, after leading white space.
  std::size_t i = 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  const std::string_view text = head.substr(i);
  if (startsWith(text, "{")) {
    if (head.find("\"asset\"") != std::string_view::npos) return "a glTF (JSON) file";
    if (head.find("\"chaoreo") != std::string_view::npos)
      return "a Chaoreo JSON file (project, model, vocabulary or sidecar)";
    return "a JSON file";
  }
  if (startsWith(text, "<")) {
    if (head.find("COLLADA") != std::string_view::npos) return "a COLLADA (DAE) file";
    return "an XML or HTML file";
  }
  return {};
}

}  // namespace chaoreo
