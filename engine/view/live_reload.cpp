#include "view/live_reload.hpp"

namespace cg::view {

void LiveReload::file_changed(double now) {
  if (!pending_) first_change_ = now;
  pending_ = true;
  last_change_ = now;
}

bool LiveReload::due(double now) const {
  return pending_ && (now - last_change_ >= settle_ || now - first_change_ >= latest_);
}

void LiveReload::succeeded() {
  pending_ = false;
  ++outcomes_;
  error_.clear();
}

void LiveReload::failed(const std::string& message) {
  pending_ = false;
  const std::string shown = message.empty() ? "the scene did not load" : message;
  if (shown != error_) ++outcomes_;
  error_ = shown;
}

}  // namespace cg::view
