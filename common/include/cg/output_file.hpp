#pragma once
// Buffered output to a file that appears only when complete: data goes to a temporary file beside
// the target, and commit() renames it into place. Destroyed without commit(), the temporary is
// removed, so a failed run never leaves a half-written output. SIGTERM, SIGINT and SIGHUP remove
// every temporary still open, then end the process as the signal would have (handlers installed
// with the first output, except for a signal started ignored or already handled).
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "cg/uninitialised_allocator.hpp"

namespace cg {

class OutputFile {
 public:
  // Throws UserError naming `path` when the temporary cannot be created.
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void put(std::string_view text);
  void put(char c) {
    if (used_ == buffer_.size()) flush();
    buffer_[used_++] = c;
  }
  // Text that reads back to the same float (see float_text.hpp); "-0" is written as "0".
  void put_float(float value);
  void put_uint(std::uint64_t value);

  // Flushes, closes and renames into place; throws UserError on any I/O failure.
  void commit();
  std::uint64_t bytes_written() const { return written_ + used_; }
  const std::string& path() const { return path_; }
  // The open file's descriptor, for another program that writes the content itself (the
  // engine's ffmpeg opens /dev/fd/N): such bytes and put()'s must not be mixed. commit() still
  // puts the file in place, and destruction without it still removes it.
  int descriptor() const { return file_ ? fileno(file_) : -1; }

 private:
  void flush();
  void ensure(std::size_t room) {
    if (buffer_.size() - used_ < room) flush();
  }

  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  std::vector<char, UninitialisedAllocator<char>> buffer_;  // not zeroed: pages fault as used
  std::size_t used_ = 0;
  std::uint64_t written_ = 0;
  bool failed_ = false;
  int cleanup_slot_ = -1;  // this temporary's entry for the signal handlers
};

}  // namespace cg
