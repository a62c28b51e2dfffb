// The one translation unit that compiles tinygltf's implementation.
#define TINYGLTF_IMPLEMENTATION
#include "core/io/gltf_writer.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/io/atomic_file_set.h"
#include "core/io/file_error.h"
#include "core/io/finite_check.h"
#include "core/io/gltf_model.h"
#include "core/io/output_lock.h"
#include "core/io/text_file.h"
#include "core/util/checksum.h"

namespace chaoreo {

namespace {

// An old .gltf larger than this is not one we wrote (the JSON part is small): leave its files.
constexpr std::uintmax_t kMaxPreviousGltfBytes = std::uintmax_t{64} << 20;

std::string serialize(tinygltf::Model& model, bool binary) {
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, binary)) {
    throw std::runtime_error("tinygltf could not serialize the model");
  }
  return std::move(out).str();
}

// glTF URIs are RFC 3986 references: a file name with spaces or non-ASCII must be escaped.
std::string percentEncoded(const std::string& name) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : name) {
    const bool unreserved = std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~';
    if (unreserved) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

// The .bin files the .gltf now at `path` refers to that an earlier export of `path` wrote:
// "<stem>.bin" (before checksummed names) or "<stem>.<16 hex>.bin", in the same folder.
std::vector<std::filesystem::path> previousBins(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return {};
  std::string text;
  try {
    text = readWholeFile(path, kMaxPreviousGltfBytes);
  } catch (const FileError&) {
    return {};
  }
  const nlohmann::json document = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!document.is_object() || !document.contains("buffers") || !document["buffers"].is_array())
    return {};
  const std::string stem = path.stem().string();
  std::vector<std::filesystem::path> bins;
  for (const auto& buffer : document["buffers"]) {
    if (!buffer.is_object() || !buffer.contains("uri") || !buffer["uri"].is_string()) continue;
    const std::string uri = buffer["uri"].get<std::string>();
    std::string name;
    if (uri == percentEncoded(stem + ".bin")) {
      name = stem + ".bin";
    } else {
      const std::string prefix = percentEncoded(stem + ".");
      if (uri.size() != prefix.size() + 16 + 4 || !uri.starts_with(prefix) ||
          !uri.ends_with(".bin"))
        continue;
      const std::string hex = uri.substr(prefix.size(), 16);
      if (!std::all_of(hex.begin(), hex.end(), [](char c) {
            return std::isdigit(static_cast<unsigned char>(c)) || (c >= 'a' && c <= 'f');
          }))
        continue;
      name = stem + "." + hex + ".bin";
    }
    bins.push_back(path.has_parent_path() ? path.parent_path() / name
                                          : std::filesystem::path(name));
  }
  return bins;
}

}  // namespace

GltfBytes formatGltf(const Clip& clip, const GltfWriteOptions& options, const std::string& binUri,
                     const Progress& progress) {
  tinygltf::Model model = gltfModelFromClip(clip, {.mesh = options.mesh}, progress);
  progress.check();
  progress.report(0.9, "writing");
  GltfBytes bytes;
  if (options.container == GltfContainer::Binary) {
    bytes.main = serialize(model, true);
    return bytes;
  }
  // tinygltf's stream writer can only embed buffers as base64 data URIs; take the buffer out,
  // serialize the rest, and point the buffer at the .bin instead.
  auto& data = model.buffers[0].data;
  bytes.bin.assign(data.begin(), data.end());
  bytes.binUri = binUri;
  data.clear();
  nlohmann::json document = nlohmann::json::parse(serialize(model, false));
  document["buffers"][0] = {{"byteLength", bytes.bin.size()}, {"uri", binUri}};
  bytes.main = document.dump(2);
  bytes.main += '\n';
  return bytes;
}

std::filesystem::path gltfBinPath(const std::filesystem::path& gltfPath, std::string_view bin) {
  std::filesystem::path binPath = gltfPath;
  binPath.replace_filename(fmt::format("{}.{:016x}.bin", gltfPath.stem().string(), fnv1a64(bin)));
  return binPath;
}

std::vector<std::filesystem::path> saveGltf(const std::filesystem::path& path, const Clip& clip,
                                            const GltfWriteOptions& options,
                                            const Progress& progress) {
  requireFiniteClip(clip);
  if (options.container == GltfContainer::Binary) {
    const GltfBytes bytes = formatGltf(clip, options, "", progress);
    progress.check();
    writeFileAtomically(path, bytes.main);
    progress.report(1.0, "done");
    return {path};
  }
  GltfBytes bytes = formatGltf(clip, options, "", progress);
  const std::filesystem::path binPath = gltfBinPath(path, bytes.bin);
  nlohmann::json document = nlohmann::json::parse(bytes.main);
  document["buffers"][0]["uri"] = percentEncoded(binPath.filename().string());
  bytes.main = document.dump(2) + "\n";
  progress.check();

  const OutputLock lock(path);
  const std::vector<std::filesystem::path> previous = previousBins(path);
  const PendingFile files[] = {{binPath, bytes.bin}, {path, bytes.main}};
  writeFileSetAtomically(files);
  // The new .gltf is in place: the old .bin is no longer referred to by anything we wrote.
  for (const auto& old : previous) {
    if (old.filename() != binPath.filename()) ::unlink(old.c_str());
  }
  progress.report(1.0, "done");
  return {binPath, path};
}

}  // namespace chaoreo
