#include "cg/error.hpp"

#include "cg/text.hpp"

namespace cg {

std::string SourcePos::str() const {
  const std::string shown = shown_path(file);
  return line > 0 ? shown + ":" + std::to_string(line) : shown;
}

}  // namespace cg
