#pragma once
// When to reload a scene whose files changed on disk, and what to show while the files on disk
// are broken. Plain logic over times in seconds (any monotonic clock); the window feeds it file
// changes and load results.
//
// Contract: a change is reloaded once the files have been quiet for `settle` seconds (an editor's
// burst of writes becomes one reload), and never later than `latest` seconds after the first
// change of a burst, however long the burst goes on. A failed load keeps its message until a
// load succeeds; the last good scene stays in use meanwhile.
#include <string>

namespace cg::view {

class LiveReload {
 public:
  explicit LiveReload(double settle = 0.1, double latest = 0.5) : settle_(settle), latest_(latest) {}

  // A file the scene depends on changed at `now`.
  void file_changed(double now);
  // True when a reload should run at `now`.
  bool due(double now) const;
  // A change is waiting for its reload.
  bool pending() const { return pending_; }
  // The outcome of the reload that due() asked for.
  void succeeded();
  void failed(const std::string& message);

  // The last failure's message while the files on disk do not load; empty when they do.
  const std::string& error() const { return error_; }
  bool broken() const { return !error_.empty(); }
  // Reloads that changed what the viewer shows: every success, and every failure whose message
  // differs from the failure before it. (While the files are broken, any change in their folders
  // retries the load; a retry that fails the same way changes nothing and is not counted.)
  int outcomes() const { return outcomes_; }

 private:

  double settle_, latest_;
  bool pending_ = false;
  double first_change_ = 0.0, last_change_ = 0.0;
  std::string error_;
  int outcomes_ = 0;
};

}  // namespace cg::view
