#pragma once
// The scene's clock: real seconds in, scene seconds out, pausable, scalable and reversible.
// Time is a double, so hours of running lose no precision worth seeing.
namespace cg::view {

class SceneClock {
 public:
  explicit SceneClock(double start = 0.0) : time_(start) {}

  void advance(double real_seconds) {
    if (!paused_) time_ += real_seconds * speed_ * (reversed_ ? -1.0 : 1.0);
  }
  double time() const { return time_; }
  void set_time(double t) { time_ = t; }

  bool paused() const { return paused_; }
  void toggle_pause() { paused_ = !paused_; }
  void set_paused(bool paused) { paused_ = paused; }
  // Speed is a positive factor, kept in [1/64, 64] and stepped by doubling or halving.
  double speed() const { return speed_; }
  void faster() { speed_ = speed_ * 2.0 > 64.0 ? 64.0 : speed_ * 2.0; }
  void slower() { speed_ = speed_ / 2.0 < 1.0 / 64.0 ? 1.0 / 64.0 : speed_ / 2.0; }
  void set_speed(double speed) { speed_ = speed > 64.0 ? 64.0 : speed < 1.0 / 64.0 ? 1.0 / 64.0 : speed; }
  bool reversed() const { return reversed_; }
  void toggle_reverse() { reversed_ = !reversed_; }
  void set_reversed(bool reversed) { reversed_ = reversed; }

 private:
  double time_;
  double speed_ = 1.0;
  bool paused_ = false;
  bool reversed_ = false;
};

}  // namespace cg::view
