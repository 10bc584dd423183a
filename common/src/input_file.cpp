#include "cg/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "cg/error.hpp"
#include "inputs_read.hpp"

namespace cg {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw UserError(SourcePos{path, 0}, what); }

std::string not_regular(unsigned mode) {
  const std::string kind = non_regular_kind(mode);
  return S_ISDIR(mode) ? "is a folder, not a file" : "is " + kind + ", not a regular file";
}

}  // namespace

std::string non_regular_kind(unsigned mode) {
  if (S_ISREG(mode)) return {};
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a named pipe (FIFO)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string human_bytes(std::uint64_t bytes) {
  char buf[32];
  const double b = static_cast<double>(bytes);
  if (bytes >= (std::uint64_t{1} << 30)) std::snprintf(buf, sizeof buf, "%.1f GiB", b / (1 << 30));
  else if (bytes >= (1u << 20)) std::snprintf(buf, sizeof buf, "%.1f MiB", b / (1 << 20));
  else if (bytes >= (1u << 10)) std::snprintf(buf, sizeof buf, "%.1f KiB", b / (1 << 10));
  else std::snprintf(buf, sizeof buf, "%llu bytes", static_cast<unsigned long long>(bytes));
  return buf;
}

InputFile::InputFile(const std::string& path, std::string_view what, std::uint64_t max_bytes)
    : path_(path), limit_(max_bytes) {
  // stat first, so that nothing but a regular file is ever opened (opening a FIFO for reading
  // waits for a writer; opening some devices has effects). The descriptor is checked again
  // after opening, in case the path changed in between.
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) fail(path, std::string("cannot open: ") + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) fail(path, not_regular(info.st_mode));
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd_ < 0) fail(path, std::string("cannot open: ") + std::strerror(errno));
  if (::fstat(fd_, &info) != 0 || !S_ISREG(info.st_mode)) {
    const unsigned mode = info.st_mode;
    ::close(fd_);
    fd_ = -1;
    fail(path, not_regular(mode));
  }
  size_ = static_cast<std::uint64_t>(info.st_size);
  if (size_ > max_bytes) {
    ::close(fd_);
    fd_ = -1;
    fail(path, "the " + std::string(what) + " is " + human_bytes(size_) + "; the limit is " + human_bytes(max_bytes));
  }
  detail::note_input_read(static_cast<unsigned long long>(info.st_dev), static_cast<unsigned long long>(info.st_ino),
                          path, what);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

std::size_t InputFile::read(void* out, std::size_t n) {
  // One byte past the limit may be read, only to notice a file that grew since it was opened.
  if (limit_ != kNoSizeLimit && limit_ + 1 - position_ < n) n = static_cast<std::size_t>(limit_ + 1 - position_);
  for (;;) {
    const ssize_t got = ::read(fd_, out, n);
    if (got >= 0) {
      position_ += static_cast<std::uint64_t>(got);
      if (position_ > limit_) fail(path_, "the file grew past its limit of " + human_bytes(limit_) + " while being read");
      return static_cast<std::size_t>(got);
    }
    if (errno != EINTR) fail(path_, std::string("cannot read: ") + std::strerror(errno));
  }
}

std::size_t InputFile::read_at(std::uint64_t offset, void* out, std::size_t n) const {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t got = ::pread(fd_, static_cast<char*>(out) + done, n - done, static_cast<off_t>(offset + done));
    if (got == 0) break;
    if (got < 0) {
      if (errno == EINTR) continue;
      fail(path_, std::string("cannot read: ") + std::strerror(errno));
    }
    done += static_cast<std::size_t>(got);
  }
  return done;
}

std::string InputFile::read_all() {
  std::string data;
  data.reserve(static_cast<std::size_t>(size_ > position_ ? size_ - position_ : 0));
  char buf[1 << 16];
  while (const std::size_t n = read(buf, sizeof buf)) data.append(buf, n);
  return data;
}

std::string read_file(const std::string& path, std::uint64_t max_bytes, std::string_view what) {
  InputFile in(path, what, max_bytes);
  return in.read_all();
}

}  // namespace cg
