#include "cg/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstring>
#include <mutex>

#include "cg/error.hpp"
#include "cg/float_text.hpp"
#include "cg/input_file.hpp"
#include "cg/pipe_write.hpp"

namespace cg {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw UserError(SourcePos{path, 0}, what); }

// A pipe's reader that quit is named as such, the same words for every writer (the video's
// ffmpeg says "Broken pipe" too).
std::string reason(int error) {
  return error == EPIPE ? "Broken pipe (the program reading it quit)" : std::strerror(error);
}

// ---- Temporaries the signal handlers remove ---------------------------------------------------
// A fixed table of lock-free slots, so the handler touches no lock and no allocator. An entry
// taken out of the table while a cleanup may be reading it is leaked, not freed.
struct TempEntry {
  int dir_fd;
  char name[256];
  std::atomic<bool> removed{false};
};
constexpr int kSlots = 64;
std::atomic<TempEntry*> g_slots[kSlots];
std::atomic<int> g_cleanups_running{0};
static_assert(std::atomic<TempEntry*>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

int register_temporary(int dir_fd, const std::string& name) {
  if (name.size() >= sizeof TempEntry::name) return -1;
  auto* entry = new TempEntry;
  entry->dir_fd = dir_fd;
  std::memcpy(entry->name, name.c_str(), name.size() + 1);
  for (int i = 0; i < kSlots; ++i) {
    TempEntry* expected = nullptr;
    if (g_slots[i].compare_exchange_strong(expected, entry)) return i;
  }
  delete entry;  // more than kSlots outputs open at once: this one is removed only by its owner
  return -1;
}

// True when a cleanup removed the temporary of `slot`.
bool temporary_removed(int slot) {
  if (slot < 0) return false;
  const TempEntry* entry = g_slots[slot].load();
  return entry && entry->removed.load();
}

void unregister_temporary(int slot) {
  if (slot < 0) return;
  TempEntry* entry = g_slots[slot].exchange(nullptr);
  if (g_cleanups_running.load() == 0) delete entry;
}

void on_signal(int sig) {
  remove_output_temporaries();
  // SA_RESETHAND put the default action back; the signal stays blocked until this returns, and
  // then ends the process the way it would have without us.
  std::raise(sig);
}

void install_signal_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
      struct sigaction old {};
      if (sigaction(sig, nullptr, &old) != 0) continue;
      if ((old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) continue;  // ignored, or not ours
      struct sigaction action {};
      action.sa_handler = on_signal;
      sigemptyset(&action.sa_mask);
      action.sa_flags = SA_RESETHAND;
      sigaction(sig, &action, nullptr);
    }
  });
}

// ---- Where an output goes ---------------------------------------------------------------------

struct Target {
  std::string dir;        // the folder holding the file that is written or replaced
  std::string name;       // its name there
  bool exists = false;
  struct stat info {};    // when it exists (links followed)
};

// Follows symbolic links at the end of `path` (not in its folders, which the kernel follows), so a
// link to a file names the file it points to, even when that file does not exist yet.
std::string follow_links(const std::string& path) {
  std::string current = path;
  for (int hop = 0; hop < 40; ++hop) {
    struct stat info {};
    if (::lstat(current.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return current;
    std::string target(static_cast<std::size_t>(info.st_size > 0 ? info.st_size : 255) + 1, '\0');
    const ssize_t n = ::readlink(current.c_str(), target.data(), target.size());
    if (n < 0 || static_cast<std::size_t>(n) >= target.size()) return current;
    target.resize(static_cast<std::size_t>(n));
    const auto slash = current.find_last_of('/');
    current = target.front() == '/' || slash == std::string::npos ? target : current.substr(0, slash + 1) + target;
  }
  return current;  // a loop of links: opening fails with ELOOP, named in the message
}

Target locate(const std::string& path) {
  if (path.empty()) fail(path, "the output file name is empty");
  Target t;
  const std::string resolved = follow_links(path);
  const auto slash = resolved.find_last_of('/');
  t.dir = slash == std::string::npos ? "." : slash == 0 ? "/" : resolved.substr(0, slash);
  t.name = slash == std::string::npos ? resolved : resolved.substr(slash + 1);
  if (t.name.empty() || t.name == "." || t.name == "..")
    fail(path, "is a folder; give a file name to write");
  t.exists = ::stat(resolved.c_str(), &t.info) == 0;
  return t;
}

// Refuses what is never written; returns true when the target is written in place.
bool check_kind(const std::string& path, const Target& t) {
  if (!t.exists) return false;
  const unsigned mode = t.info.st_mode;
  if (S_ISDIR(mode)) fail(path, "is a folder; give a file name to write");
  if (S_ISBLK(mode)) fail(path, "is a block device; the toolchain does not write over disks");
  if (S_ISSOCK(mode)) fail(path, "is a socket; give a file name to write");
  return S_ISCHR(mode) || S_ISFIFO(mode);
}

long name_max(int dir_fd) {
  const long n = ::fpathconf(dir_fd, _PC_NAME_MAX);
  return n > 0 ? n : 255;
}

// ".<start of name>.tmp-XXXXXX", cut to fit `max` bytes.
std::string temporary_name(const std::string& name, long max, unsigned long long salt) {
  static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  constexpr std::size_t kDecoration = 1 + 5 + 6;  // "." ".tmp-" XXXXXX
  const std::size_t room = static_cast<std::size_t>(max) > kDecoration ? static_cast<std::size_t>(max) - kDecoration : 0;
  std::string out(1, '.');
  out.append(name, 0, room).append(".tmp-");
  for (int i = 0; i < 6; ++i, salt /= 36) out += kAlphabet[salt % 36];
  return out;
}

// Whether an unnamed file (O_TMPFILE) can later be given a name: linkat() through its
// /proc/self/fd entry, which needs /proc.
bool can_name_unnamed_files() {
  static const bool yes = ::access("/proc/self/fd", X_OK) == 0;
  return yes;
}

// An unnamed regular file in `dir_fd`'s folder, or -1 where the file system (or the kernel) has
// none. Nothing of it is left in the folder if the process dies, SIGKILL included.
int open_unnamed(int dir_fd) {
  if (!can_name_unnamed_files()) return -1;
  return ::openat(dir_fd, ".", O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
}

unsigned long long next_salt() {
  static std::atomic<unsigned long long> counter{0};
  unsigned long long x = static_cast<unsigned long long>(
                             std::chrono::steady_clock::now().time_since_epoch().count()) ^
                         (static_cast<unsigned long long>(::getpid()) << 32) ^ (counter.fetch_add(1) * 0x9E3779B97F4A7C15ull);
  x ^= x >> 33, x *= 0xff51afd7ed558ccdull, x ^= x >> 33;
  return x;
}

}  // namespace

void remove_output_temporaries() {
  g_cleanups_running.fetch_add(1);
  for (auto& slot : g_slots)
    if (TempEntry* entry = slot.load()) {
      if (entry->name[0] != 0) ::unlinkat(entry->dir_fd, entry->name, 0);  // "": an unnamed temporary
      entry->removed.store(true);
    }
  g_cleanups_running.fetch_sub(1);
}

void check_output_path(const std::string& path) {
  if (!path.empty() && path.back() == '/') fail(path, "is a folder; give a file name to write");
  const Target t = locate(path);
  check_kind(path, t);
  struct stat dir {};
  if (::stat(t.dir.c_str(), &dir) != 0) fail(path, "cannot write: " + reason(errno));
  if (!S_ISDIR(dir.st_mode)) fail(path, "cannot write: " + reason(ENOTDIR));
  if (t.exists) return;
  const long max = ::pathconf(t.dir.c_str(), _PC_NAME_MAX);
  if (max > 0 && static_cast<long>(t.name.size()) > max)
    fail(path, "cannot write: the name is " + std::to_string(t.name.size()) + " bytes long; this folder allows " +
                   std::to_string(max));
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  if (!path_.empty() && path_.back() == '/') fail(path_, "is a folder; give a file name to write");
  const Target t = locate(path_);
  in_place_ = check_kind(path_, t);
  if (in_place_) {
    // Written where it is: a FIFO without a reader fails at once (ENXIO) instead of waiting.
    fd_ = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) {
      if (errno == ENXIO && S_ISFIFO(t.info.st_mode))
        fail(path_, "is a named pipe (FIFO) that nothing reads; start its reader first");
      fail(path_, "cannot write: " + reason(errno));
    }
    const int flags = ::fcntl(fd_, F_GETFL);
    if (flags >= 0) ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
  } else {
    dir_fd_ = ::open(t.dir.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
    if (dir_fd_ < 0) fail(path_, "cannot write: " + reason(errno));
    const long max = name_max(dir_fd_);
    if (static_cast<long>(t.name.size()) > max) {
      ::close(dir_fd_);
      dir_fd_ = -1;
      fail(path_, "cannot write: the name is " + std::to_string(t.name.size()) + " bytes long; this folder allows " +
                      std::to_string(max));
    }
    install_signal_handlers();
    final_name_ = t.name;
    name_max_ = max;
    fd_ = open_unnamed(dir_fd_);
    unnamed_ = fd_ >= 0;
    // An unnamed temporary has nothing to remove, but a cleanup still marks it, so that its
    // commit() fails as a named one's does.
    if (unnamed_) cleanup_slot_ = register_temporary(dir_fd_, "");
    if (!unnamed_) {
      const int error = create_named_temporary(O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC);
      if (error != 0) {
        ::close(dir_fd_);
        dir_fd_ = -1;
        fail(path_, "cannot write: " + reason(error));
      }
    }
    // A replaced file keeps its permissions.
    if (t.exists) ::fchmod(fd_, t.info.st_mode & 07777);
  }
  buffer_.resize(std::size_t{1} << 20);
}

OutputFile::~OutputFile() { discard(); }

int OutputFile::create_named_temporary(int open_flags) {
  const int unnamed_slot = open_flags == 0 ? cleanup_slot_ : -1;
  if (temporary_removed(unnamed_slot)) return EINTR;
  // Leaves the unnamed file's slot in place until the named one is registered.
  struct Release {
    int slot;
    ~Release() { unregister_temporary(slot); }
  } release{unnamed_slot};
  cleanup_slot_ = -1;
  for (int attempt = 0;; ++attempt) {
    temp_name_ = temporary_name(final_name_, name_max_, next_salt());
    // Registered before it exists, so a signal arriving the moment it is created (from any
    // thread) still finds it; removing a name that does not exist yet is harmless.
    cleanup_slot_ = register_temporary(dir_fd_, temp_name_);
    int error = 0;
    if (open_flags != 0) {
      fd_ = ::openat(dir_fd_, temp_name_.c_str(), open_flags, 0666);
      if (fd_ < 0) error = errno;
    } else {
      const std::string self = "/proc/self/fd/" + std::to_string(fd_);
      if (::linkat(AT_FDCWD, self.c_str(), dir_fd_, temp_name_.c_str(), AT_SYMLINK_FOLLOW) != 0) error = errno;
    }
    if (error == 0) return 0;
    unregister_temporary(cleanup_slot_);
    cleanup_slot_ = -1;
    temp_name_.clear();
    if (error != EEXIST || attempt >= 100) return error;
  }
}

void OutputFile::discard() {
  complete_ = false;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (dir_fd_ >= 0) {
    if (!temp_name_.empty()) ::unlinkat(dir_fd_, temp_name_.c_str(), 0);
    unregister_temporary(cleanup_slot_);
    cleanup_slot_ = -1;
    ::close(dir_fd_);
    dir_fd_ = -1;
  }
}

void OutputFile::write_out(const char* data, std::size_t size) {
  written_ += size;
  while (size > 0 && write_errno_ == 0) {
    // A FIFO's reader may quit: EPIPE, not a silent SIGPIPE (cg/pipe_write.hpp).
    const ssize_t n = in_place_ ? write_without_sigpipe(fd_, data, size) : ::write(fd_, data, size);
    if (n < 0) {
      if (errno != EINTR) write_errno_ = errno;
      continue;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

void OutputFile::flush() {
  if (used_ == 0) return;
  write_out(buffer_.data(), used_);
  used_ = 0;
}

void OutputFile::put(std::string_view text) {
  if (text.size() > buffer_.size() - used_) flush();
  if (text.size() > buffer_.size()) {
    write_out(text.data(), text.size());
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

bool OutputFile::finish_writing(bool may_take_final_name) {
  if (complete_) return false;
  if (fd_ < 0) fail(path_, "write failed: the output was already closed");
  flush();
  int error = write_errno_;
  if (unnamed_) {
    error = close_keeping_open(error);
    if (error == 0 && may_take_final_name && name_unnamed_as_final()) return true;
    // The file gets a temporary name now, complete; the moment between this and the rename is
    // the only one in which a SIGKILL leaves a temporary behind.
    if (error == 0) error = create_named_temporary(0);
  }
  if (fd_ >= 0 && ::close(fd_) != 0 && error == 0) error = errno;
  fd_ = -1;
  if (error != 0) {
    discard();
    fail(path_, "write failed: " + reason(error));
  }
  complete_ = true;
  return false;
}

void OutputFile::complete() { finish_writing(false); }

void OutputFile::commit() {
  if (finish_writing(true)) return;  // named in place whole: nothing was there to replace
  int error = 0;
  if (!in_place_ && temporary_removed(cleanup_slot_)) error = EINTR;
  if (error != 0) {
    discard();
    fail(path_, "write failed: " + reason(error));
  }
  if (in_place_) return;
  if (::renameat(dir_fd_, temp_name_.c_str(), dir_fd_, final_name_.c_str()) != 0) {
    error = errno;
    discard();
    fail(path_, "cannot create: " + reason(error));
  }
  temp_name_.clear();  // nothing left to remove
  discard();
}

int OutputFile::close_keeping_open(int error) {
  // A file's write errors may surface only when it is closed (network file systems): they are
  // known before it is named, and a duplicate keeps it open for linkat.
  const int kept = error == 0 ? ::fcntl(fd_, F_DUPFD_CLOEXEC, 0) : -1;
  if (error == 0 && kept < 0) error = errno;
  if (::close(fd_) != 0 && error == 0) error = errno;
  fd_ = kept;
  return error;
}

bool OutputFile::name_unnamed_as_final() {
  if (temporary_removed(cleanup_slot_)) return false;  // a signal arrived: commit() reports it
  const std::string self = "/proc/self/fd/" + std::to_string(fd_);
  if (::linkat(AT_FDCWD, self.c_str(), dir_fd_, final_name_.c_str(), AT_SYMLINK_FOLLOW) != 0) return false;
  discard();
  return true;
}

}  // namespace cg
