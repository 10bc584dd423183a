#include "cg/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

#include "cg/error.hpp"
#include "cg/float_text.hpp"

namespace cg {

OutputFile::OutputFile(std::string path)
    : path_(std::move(path)), buffer_(std::size_t{1} << 20) {
  struct stat info {};
  if (::stat(path_.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    throw UserError(SourcePos{path_, 0}, "is a folder; give a file name to write");
  temp_path_ = path_ + ".tmp-" + std::to_string(::getpid());
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (!file_)
    throw UserError(SourcePos{path_, 0}, std::string("cannot write: ") + std::strerror(errno));
}

OutputFile::~OutputFile() {
  if (file_) {
    std::fclose(file_);
    std::remove(temp_path_.c_str());
  }
}

void OutputFile::flush() {
  if (used_ == 0) return;
  if (std::fwrite(buffer_.data(), 1, used_, file_) != used_) failed_ = true;
  written_ += used_;
  used_ = 0;
}

void OutputFile::put(std::string_view text) {
  if (text.size() > buffer_.size() - used_) flush();
  if (text.size() > buffer_.size()) {
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) failed_ = true;
    written_ += text.size();
    return;
  }
  std::memcpy(buffer_.data() + used_, text.data(), text.size());
  used_ += text.size();
}

void OutputFile::put_float(float value) {
  ensure(kMaxFloatChars);
  used_ = static_cast<std::size_t>(format_float(buffer_.data() + used_, value) - buffer_.data());
}

void OutputFile::put_uint(std::uint64_t value) {
  ensure(24);
  auto res = std::to_chars(buffer_.data() + used_, buffer_.data() + buffer_.size(), value);
  used_ = static_cast<std::size_t>(res.ptr - buffer_.data());
}

void OutputFile::commit() {
  flush();
  const bool close_failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (failed_ || close_failed) {
    const std::string reason = std::strerror(errno);
    std::remove(temp_path_.c_str());
    throw UserError(SourcePos{path_, 0}, "write failed: " + reason);
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp_path_.c_str());
    throw UserError(SourcePos{path_, 0}, "cannot create: " + reason);
  }
}

}  // namespace cg
