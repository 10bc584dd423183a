#pragma once
// A FrameSink that encodes the frames as one video file (--output NAME.mp4 / .webm / .gif,
// output/video_format.hpp) by piping them, as they are drawn, to Debian's `ffmpeg` program.
//
// Contract, beyond FrameSink's:
//  - no frame is ever stored as an image file: the raw pixels go down ffmpeg's standard input;
//  - the video appears whole or not at all: ffmpeg writes into the temporary of a cg::OutputFile
//    (through /dev/fd/3, so it never learns the temporary's name and cannot re-create it once
//    removed), which finish() renames into place only after ffmpeg exited with success. A failure
//    (ffmpeg missing, refusing its input, dying), a sink destroyed unfinished, or SIGINT, SIGTERM
//    or SIGHUP (OutputFile's handlers) leaves no file behind;
//  - a missing ffmpeg is one error naming the output, raised by the constructor, before any
//    frame is drawn.
//  - ffmpeg's exit status is not trusted alone: a regular file must read back as a whole file of
//    its container (output/video_check.hpp) before it replaces anything;
//  - ffmpeg is found on $PATH by posix_spawnp.
// Writing to a dead ffmpeg gives EPIPE, not SIGPIPE: SIGPIPE is blocked around each write to its
// pipe, in the writing thread only (cg/pipe_write.hpp); the process's SIGPIPE is left alone.
#include <cstdint>
#include <memory>
#include <string>

#include "output/frame_sink.hpp"
#include "output/video_format.hpp"

namespace cg {
class OutputFile;
}

namespace cg::output {

class VideoSink final : public FrameSink {
 public:
  // Starts ffmpeg. Throws UserError naming `path` when it cannot.
  VideoSink(const std::string& path, VideoKind kind, int width, int height, double fps);
  ~VideoSink() override;
  VideoSink(const VideoSink&) = delete;
  VideoSink& operator=(const VideoSink&) = delete;

  void write(int index, Image&& frame) override;
  // Ends ffmpeg's input, waits for it, and puts the file in place.
  void finish() override;
  Image spare() override { return std::move(last_); }

  // After finish(): the file's size in bytes (0 for a device or FIFO written in place).
  std::uint64_t bytes() const { return bytes_; }
  // Whether the output is a device or FIFO written in place (cg::OutputFile::in_place).
  bool in_place() const { return in_place_; }
  // After finish() into a device or FIFO (which cannot be read back): what ffmpeg printed, if
  // anything, for the caller to pass on; else empty.
  const std::string& warning() const { return warning_; }

 private:
  // Throws "<what> after N frames: ffmpeg: <its last error line, or how it ended>"; the
  // temporary is removed first.
  [[noreturn]] void fail(const std::string& what, int status);
  [[noreturn]] void stop_and_fail(const std::string& what);  // ends ffmpeg's input, waits, fails
  int wait_for_ffmpeg();  // its exit status (128 + signal when killed)
  std::string ffmpeg_message() const;

  std::string path_;
  VideoKind kind_;
  int width_, height_;
  std::unique_ptr<OutputFile> out_;
  int pid_ = -1;
  int stdin_fd_ = -1;
  int stderr_fd_ = -1;  // an unnamed temporary file holding what ffmpeg says
  int frames_ = 0;
  std::uint64_t bytes_ = 0;
  bool in_place_ = false;
  std::string warning_;
  Image last_;
};

}  // namespace cg::output
