#include "ui/app/software_rendering.h"

#include <malloc.h>

namespace chaoreo {

void keepFreedMemoryForRendering() {
  // Blocks under 1 MiB (Mesa's per-draw vertex buffers) come from the heap, and up to 1 GiB
  // of free heap is kept. Larger blocks (framebuffers, a window's back buffer) still get
  // fresh pages: reused heap memory there let stale pixels of freed framebuffers show up in
  // new ones under llvmpipe (seen in window grabs with a 256 MiB threshold).
  mallopt(M_MMAP_THRESHOLD, 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

}  // namespace chaoreo
