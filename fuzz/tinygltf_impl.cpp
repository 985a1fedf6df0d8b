// tinygltf's implementation, compiled with the fuzzing flags (fuzz/CMakeLists.txt). Images are never
// decoded by the readers (they install their own image loader), so stb_image is left out
// (TINYGLTF_NO_STB_IMAGE and TINYGLTF_NO_STB_IMAGE_WRITE come from the target's definitions).
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
