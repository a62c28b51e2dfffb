#pragma once
// Mesa's software renderer (llvmpipe) allocates and frees large vertex buffers on every draw;
// with glibc's defaults each of them is a fresh mmap and thousands of page faults per frame,
// which more than halves the frame rate. Keeping freed memory in the heap avoids that.

namespace chaoreo {

// Call once at start-up, before any OpenGL context exists. Harmless with a GPU driver.
void keepFreedMemoryForRendering();

}  // namespace chaoreo
