#include "ui/app/software_rendering.h"

#include <malloc.h>

namespace chaoreo {

void keepFreedMemoryForRendering() {
  // Blocks under 256 MiB come from the heap, and up to 1 GiB of free heap is kept.
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

}  // namespace chaoreo
