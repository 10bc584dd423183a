#include "cg/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <climits>
#include <csignal>
#include <cstring>
#include <mutex>

#include "cg/error.hpp"
#include "cg/float_text.hpp"

namespace cg {

namespace {

// SIGTERM, SIGINT and SIGHUP remove the temporaries of the outputs still open, then end the
// process as the signal would have. A slot holds a copy of one temporary's name, so the handler
// reads no memory an OutputFile may be freeing; a slot is ready only once its name is whole.
constexpr int kCleanupSlots = 64;
struct CleanupSlot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 ready
  char path[PATH_MAX];
};
CleanupSlot cleanup_slots[kCleanupSlots];

extern "C" void remove_temporaries_and_reraise(int signal) {
  for (CleanupSlot& slot : cleanup_slots)
    if (slot.state.load() == 2) ::unlink(slot.path);
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

void install_cleanup_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int signal : {SIGTERM, SIGINT, SIGHUP}) {
      struct sigaction old {};
      // A signal started ignored (nohup) or already handled is left to its owner.
      if (sigaction(signal, nullptr, &old) != 0 || (old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) continue;
      struct sigaction act {};
      act.sa_handler = remove_temporaries_and_reraise;
      sigfillset(&act.sa_mask);
      sigaction(signal, &act, nullptr);
    }
  });
}

// The slot now naming `path` (registered before the file exists, so a signal arriving the moment
// it appears still removes it), or -1 when all are taken or the name is too long.
int register_temporary(const std::string& path) {
  install_cleanup_handlers();
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kCleanupSlots; ++i) {
    int expected = 0;
    if (!cleanup_slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(cleanup_slots[i].path, path.c_str(), path.size() + 1);
    cleanup_slots[i].state.store(2);
    return i;
  }
  return -1;
}

void unregister_temporary(int slot) {
  if (slot >= 0) cleanup_slots[slot].state.store(0);
}

}  // namespace

OutputFile::OutputFile(std::string path)
    : path_(std::move(path)), buffer_(std::size_t{1} << 20) {
  struct stat info {};
  if (::stat(path_.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    throw UserError(SourcePos{path_, 0}, "is a folder; give a file name to write");
  temp_path_ = path_ + ".tmp-" + std::to_string(::getpid());
  cleanup_slot_ = register_temporary(temp_path_);
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (!file_) {
    unregister_temporary(cleanup_slot_);
    throw UserError(SourcePos{path_, 0}, std::string("cannot write: ") + std::strerror(errno));
  }
}

OutputFile::~OutputFile() {
  if (file_) {
    std::fclose(file_);
    std::remove(temp_path_.c_str());
  }
  unregister_temporary(cleanup_slot_);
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
