#pragma once
// What a file's first bytes say it is, for readers that find another kind of file than they
// read: "x.glb: this is a binary glTF (GLB) file, not a BVH file" says what went wrong where
// "binary data (a NUL byte at offset 20)" or "expected 'HIERARCHY', found 'glTF'" did not.

#include <string_view>

namespace chaoreo {

// "a binary glTF (GLB) file", "a PNG image", ...; empty when the bytes match no kind known
// here. `head` is the file's start (a few kB are enough).
std::string_view recognisedFileKind(std::string_view head);

}  // namespace chaoreo
