// Fuzz target for the BVH reader and the conversion to a clip: any input must either load
// or throw FileError — never crash, hang, or allocate by an unchecked count.

#include <cstdint>
#include <string_view>

#include "core/io/bvh_import.h"
#include "core/io/bvh_reader.h"
#include "core/io/bvh_writer.h"
#include "core/io/file_error.h"
#include "core/motion/forward_kinematics.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const chaoreo::BvhDocument doc = chaoreo::parseBvh(text, "fuzz.bvh");
    const chaoreo::Clip clip = chaoreo::clipFromBvh(doc);
    if (clip.motion.frameCount() > 0) {
      chaoreo::forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, 0));
    }
    // What we write, we must read back.
    chaoreo::parseBvh(chaoreo::formatBvh(doc), "fuzz-roundtrip.bvh");
  } catch (const chaoreo::FileError&) {
  }
  return 0;
}
