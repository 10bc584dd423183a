#pragma once
// An in-memory text sink with OutputFile's put interface, so one formatting routine can write
// to either (model writers format chunks in parallel into these, then write them in order).
#include <cstdint>
#include <string_view>
#include <vector>

#include "cg/float_text.hpp"

namespace cg {

class TextBuffer {
 public:
  void clear() { data_.clear(); }
  void reserve(std::size_t bytes) { data_.reserve(bytes); }
  void put(char c) { data_.push_back(c); }
  void put(std::string_view text) { data_.insert(data_.end(), text.begin(), text.end()); }
  // As OutputFile::put_float (see float_text.hpp for the contract).
  void put_float(float value);
  void put_uint(std::uint64_t value);
  std::string_view view() const { return {data_.data(), data_.size()}; }

 private:
  std::vector<char> data_;
};

}  // namespace cg
