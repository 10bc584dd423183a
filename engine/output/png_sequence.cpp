#include "output/png_sequence.hpp"

#include <stdexcept>
#include <string_view>

#include "cg/error.hpp"
#include "cg/output_file.hpp"
#include "cg/png_write.hpp"

namespace cg::output {

void PngSequence::write(int index, Image&& frame) {
  const std::string path = path_of_(index);
  try {
    encode_png(frame, png_);
  } catch (const std::runtime_error& e) {
    throw UserError(SourcePos{path, 0}, e.what());
  }
  OutputFile out(path);
  out.put(std::string_view(reinterpret_cast<const char*>(png_.data()), png_.size()));
  out.commit();
  last_ = std::move(frame);
}

}  // namespace cg::output
