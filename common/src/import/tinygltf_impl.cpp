// tinygltf's implementation, compiled here (with the same options as gltf_import.cpp) so that the
// sanitizers and the fuzzer see into it. Images are not decoded by tinygltf (decode_image does,
// with its limits), and it writes nothing.
#include <nlohmann/json.hpp>
#define TINYGLTF_NO_INCLUDE_JSON
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
