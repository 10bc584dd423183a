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

void LiveReload::finish() {
  pending_ = false;
  ++attempts_;
}

void LiveReload::succeeded() {
  finish();
  error_.clear();
}

void LiveReload::failed(const std::string& message) {
  finish();
  error_ = message.empty() ? "the scene did not load" : message;
}

}  // namespace cg::view
