#include "output/inputs_guard.hpp"

#include "cg/input_file.hpp"

namespace cg::engine {

std::string overwrite_refusal(const RunInputs& inputs, const std::string& path) {
  if (std::string refusal = inputs.overwrite_refusal(path); !refusal.empty()) return refusal;
  const std::string read = input_read_as(path);
  return read.empty() ? read : read + " of this run; an output never overwrites an input";
}

}  // namespace cg::engine
