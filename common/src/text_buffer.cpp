#include "cg/text_buffer.hpp"

#include <charconv>

namespace cg {

void TextBuffer::put_float(float value) {
  const std::size_t at = data_.size();
  data_.resize(at + kMaxFloatChars);
  data_.resize(static_cast<std::size_t>(format_float(data_.data() + at, value) - data_.data()));
}

void TextBuffer::put_uint(std::uint64_t value) {
  const std::size_t at = data_.size();
  data_.resize(at + 24);
  auto res = std::to_chars(data_.data() + at, data_.data() + data_.size(), value);
  data_.resize(static_cast<std::size_t>(res.ptr - data_.data()));
}

}  // namespace cg
