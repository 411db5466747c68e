// tinygltf's implementation for the Windows build (Debian ships libtinygltf as a Linux shared library only),
// compiled from the same package's header with its default options, as Debian's library is; stb comes from
// stb_impl.cpp.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
