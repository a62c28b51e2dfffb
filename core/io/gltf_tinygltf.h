#pragma once
// The one way Chaoreo includes Debian's tinygltf: without its image codecs (stb is not
// packaged beside it, and a clip has no images). gltf_writer.cpp holds TINYGLTF_IMPLEMENTATION.

#ifndef TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE
#endif
#ifndef TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#endif
#ifndef TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#endif
#include <tiny_gltf.h>
