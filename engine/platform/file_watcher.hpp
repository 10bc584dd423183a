#pragma once
// Tells the window when files change on disk: written in place, replaced by a rename over them
// (how many editors save), deleted or created. It watches the files' folders, not the files: a
// watch on a file would follow its old inode away after a rename-over. Linux inotify where it is
// available; otherwise, or when told to, stat() polling at a fixed interval. No GL here.
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace cg::platform {

class FileWatcher {
 public:
  enum class Mode { kAuto, kPolling };
  explicit FileWatcher(Mode mode = Mode::kAuto, double poll_interval_seconds = 0.25);
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  // From now on watches exactly `files` (relative paths against the working directory).
  void watch(const std::vector<std::string>& files);

  struct Changes {
    bool watched = false;  // a watched file changed, appeared or went
    bool folder = false;   // something else changed in a watched file's folder
  };
  // What changed since the last poll (or watch); never blocks.
  Changes poll();

  bool uses_inotify() const { return inotify_fd_ >= 0; }

 private:
  struct Stamp {
    bool exists = false;
    unsigned long long device = 0, inode = 0, size = 0;
    long long modified_ns = 0, changed_ns = 0;
    bool operator==(const Stamp&) const = default;
  };
  static Stamp stamp_of(const std::string& path);
  bool start_inotify();
  void stop_inotify();
  Changes poll_inotify();
  Changes poll_stats();

  Mode mode_;
  double interval_;
  double last_poll_ = -1e300;
  int inotify_fd_ = -1;
  std::unordered_map<int, std::string> folder_of_watch_;   // inotify watch -> folder
  std::unordered_set<std::string> files_;                  // absolute, normalised
  std::unordered_map<std::string, Stamp> file_stamps_;     // polling: per file
  std::unordered_map<std::string, Stamp> folder_stamps_;   // polling: per folder
};

}  // namespace cg::platform
