#include "platform/file_watcher.hpp"

#include <sys/inotify.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>

namespace cg::platform {

namespace {

namespace fs = std::filesystem;

constexpr unsigned kFolderEvents = IN_CLOSE_WRITE | IN_MODIFY | IN_ATTRIB | IN_CREATE | IN_DELETE |
                                   IN_MOVED_FROM | IN_MOVED_TO | IN_DELETE_SELF | IN_MOVE_SELF;

std::string normalised(const std::string& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  return (ec ? fs::path(path) : absolute).lexically_normal().string();
}

std::string folder_of(const std::string& normalised_path) {
  const fs::path parent = fs::path(normalised_path).parent_path();
  return parent.empty() ? std::string("/") : parent.string();
}

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

FileWatcher::FileWatcher(Mode mode, double poll_interval_seconds)
    : mode_(mode), interval_(poll_interval_seconds) {}

FileWatcher::~FileWatcher() { stop_inotify(); }

FileWatcher::Stamp FileWatcher::stamp_of(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return {};
  Stamp s;
  s.exists = true;
  s.device = static_cast<unsigned long long>(st.st_dev);
  s.inode = static_cast<unsigned long long>(st.st_ino);
  s.size = static_cast<unsigned long long>(st.st_size);
  s.modified_ns = static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
  s.changed_ns = static_cast<long long>(st.st_ctim.tv_sec) * 1000000000LL + st.st_ctim.tv_nsec;
  return s;
}

void FileWatcher::stop_inotify() {
  if (inotify_fd_ >= 0) close(inotify_fd_);
  inotify_fd_ = -1;
  folder_of_watch_.clear();
}

bool FileWatcher::start_inotify() {
  inotify_fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (inotify_fd_ < 0) return false;
  std::unordered_set<std::string> folders;
  for (const std::string& f : files_) folders.insert(folder_of(f));
  for (const std::string& folder : folders) {
    const int wd = inotify_add_watch(inotify_fd_, folder.c_str(), kFolderEvents);
    if (wd < 0) {  // a folder we may not watch (or the watch limit): poll everything instead
      stop_inotify();
      return false;
    }
    folder_of_watch_[wd] = folder;
  }
  return true;
}

void FileWatcher::watch(const std::vector<std::string>& files) {
  stop_inotify();
  files_.clear();
  file_stamps_.clear();
  folder_stamps_.clear();
  for (const std::string& f : files) files_.insert(normalised(f));
  if (mode_ == Mode::kAuto && start_inotify()) return;
  for (const std::string& f : files_) {
    file_stamps_[f] = stamp_of(f);
    folder_stamps_[folder_of(f)] = stamp_of(folder_of(f));
  }
  last_poll_ = seconds_now();
}

FileWatcher::Changes FileWatcher::poll() { return inotify_fd_ >= 0 ? poll_inotify() : poll_stats(); }

FileWatcher::Changes FileWatcher::poll_inotify() {
  Changes changes;
  alignas(inotify_event) char buffer[8192];
  for (;;) {
    const ssize_t n = read(inotify_fd_, buffer, sizeof buffer);
    if (n <= 0) break;  // EAGAIN: nothing more for now
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
      at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
      if (e->mask & IN_Q_OVERFLOW) {  // events were lost: assume the worst
        changes.watched = true;
        continue;
      }
      const auto folder = folder_of_watch_.find(e->wd);
      if (folder == folder_of_watch_.end()) continue;
      if (e->mask & (IN_DELETE_SELF | IN_MOVE_SELF)) {
        changes.watched = true;  // the folder itself went: so did the files in it
        continue;
      }
      if (e->len == 0) continue;
      const std::string path = (fs::path(folder->second) / e->name).string();
      if (files_.count(path)) changes.watched = true;
      else changes.folder = true;
    }
  }
  return changes;
}

FileWatcher::Changes FileWatcher::poll_stats() {
  Changes changes;
  const double now = seconds_now();
  if (now - last_poll_ < interval_) return changes;
  last_poll_ = now;
  for (auto& [path, stamp] : file_stamps_) {
    const Stamp fresh = stamp_of(path);
    if (!(fresh == stamp)) changes.watched = true, stamp = fresh;
  }
  // A folder's times change when an entry in it is created, removed or renamed.
  for (auto& [path, stamp] : folder_stamps_) {
    const Stamp fresh = stamp_of(path);
    if (!(fresh == stamp)) changes.folder = true, stamp = fresh;
  }
  return changes;
}

}  // namespace cg::platform
