// The one translation unit that compiles tinygltf's implementation.
#define TINYGLTF_IMPLEMENTATION
#include "core/io/gltf_writer.h"

#include <cctype>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/io/file_error.h"
#include "core/io/gltf_model.h"
#include "core/io/text_file.h"

namespace chaoreo {

namespace {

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

std::filesystem::path gltfBinPath(const std::filesystem::path& gltfPath) {
  std::filesystem::path bin = gltfPath;
  bin.replace_extension(".bin");
  return bin;
}

void saveGltf(const std::filesystem::path& path, const Clip& clip, const GltfWriteOptions& options,
              const Progress& progress) {
  const std::filesystem::path binPath = gltfBinPath(path);
  const GltfBytes bytes =
      formatGltf(clip, options, percentEncoded(binPath.filename().string()), progress);
  progress.check();
  if (options.container == GltfContainer::Separate) writeFileAtomically(binPath, bytes.bin);
  writeFileAtomically(path, bytes.main);
  progress.report(1.0, "done");
}

}  // namespace chaoreo
