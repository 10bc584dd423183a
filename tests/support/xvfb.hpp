#pragma once
// A private X server (Xvfb) for window tests. Xvfb picks a free display itself (-displayfd), so
// tests never race each other or a server still shutting down, as `xvfb-run -a` can.
#include <sys/types.h>

#include <string>

namespace cg::test {

class Xvfb {
 public:
  // Starts Xvfb with one screen of the given size; display() is empty if it could not start.
  explicit Xvfb(const std::string& screen = "640x480x24");
  ~Xvfb();
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;

  // ":N", for DISPLAY.
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

}  // namespace cg::test
