#pragma once
// The one check every writer of the engine makes before it writes (--output frames and videos,
// --export and the files beside a .gltf, screenshots): never over a file the run read.
#include <string>

#include "output/output_names.hpp"

namespace cg::engine {

// RunInputs::overwrite_refusal for `path`, extended to every other file the process read since
// cg::record_inputs_read() (cg/input_file.hpp): a .gltf's buffers and images, an OBJ's material
// library, a model imported as several parts. Empty when `path` may be written.
std::string overwrite_refusal(const RunInputs& inputs, const std::string& path);

}  // namespace cg::engine
