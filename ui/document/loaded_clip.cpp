#include "ui/document/loaded_clip.h"

namespace chaoreo {

LoadedClip makeLoadedClip(Clip clip) {
  LoadedClip loaded;
  loaded.extent = measureClipExtent(clip);
  loaded.clip = std::make_shared<const Clip>(std::move(clip));
  return loaded;
}

}  // namespace chaoreo
