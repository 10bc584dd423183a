#pragma once
// A FrameSink that writes each frame as a PNG file (cg::encode_png, written atomically through
// OutputFile), on the calling thread. Wrap it in a BackgroundSink to take the work off the
// render thread.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "output/frame_sink.hpp"

namespace cg::output {

class PngSequence final : public FrameSink {
 public:
  // path_of(index) names frame index's file.
  explicit PngSequence(std::function<std::string(int)> path_of) : path_of_(std::move(path_of)) {}

  void write(int index, Image&& frame) override;
  void finish() override {}
  Image spare() override { return std::move(last_); }

 private:
  std::function<std::string(int)> path_of_;
  std::vector<std::uint8_t> png_;  // reused: the encoded file
  Image last_;                     // the frame just written, handed back by spare()
};

}  // namespace cg::output
