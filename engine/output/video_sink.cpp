#include "output/video_sink.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "cg/error.hpp"
#include "cg/output_file.hpp"
#include "cg/pipe_write.hpp"
#include "output/video_check.hpp"

extern char** environ;

namespace cg::output {

namespace {

constexpr int kOutputFd = 3;  // ffmpeg's fd for the output: it opens /dev/fd/3

bool seekable(int fd) {
  struct stat info {};
  return ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode);
}

}  // namespace

VideoSink::VideoSink(const std::string& path, VideoKind kind, int width, int height, double fps)
    : path_(path), kind_(kind), width_(width), height_(height) {
  const std::string ffmpeg = "ffmpeg";  // found on $PATH by posix_spawnp
  out_ = std::make_unique<OutputFile>(path);
  VideoRequest request;
  request.kind = kind;
  request.width = width;
  request.height = height;
  request.fps = fps;
  request.output = "/dev/fd/" + std::to_string(kOutputFd);
  request.seekable = seekable(out_->descriptor());
  std::vector<std::string> args = ffmpeg_arguments(request);
  args.insert(args.begin(), ffmpeg);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int in[2];
  if (::pipe2(in, O_CLOEXEC) != 0) throw UserError(SourcePos{path, 0}, std::string("cannot start ffmpeg: ") + std::strerror(errno));
  char err_template[] = "/tmp/cg-ffmpeg-XXXXXX";
  stderr_fd_ = ::mkostemp(err_template, O_CLOEXEC);
  if (stderr_fd_ >= 0) ::unlink(err_template);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  if (stderr_fd_ >= 0) posix_spawn_file_actions_adddup2(&actions, stderr_fd_, 2);
  posix_spawn_file_actions_adddup2(&actions, out_->descriptor(), kOutputFd);
  pid_t pid = -1;
  const int spawned = ::posix_spawnp(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in[0]);
  if (spawned != 0) {
    // The destructor does not run for a constructor that throws: everything opened goes here
    // (out_, a member, removes its temporary itself).
    ::close(in[1]);
    if (stderr_fd_ >= 0) ::close(stderr_fd_), stderr_fd_ = -1;
    if (spawned == ENOENT)
      throw UserError(SourcePos{path, 0}, std::string("writing a video (") + video_description(kind) +
                                              ") needs the ffmpeg program, which is not on the PATH; install it "
                                              "(scripts/install-deps.sh does), or write PNG frames (--output NAME.png)");
    throw UserError(SourcePos{path, 0}, "cannot start " + ffmpeg + ": " + std::strerror(spawned));
  }
  pid_ = pid;
  stdin_fd_ = in[1];
}

VideoSink::~VideoSink() {
  if (stdin_fd_ >= 0) ::close(stdin_fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    wait_for_ffmpeg();
  }
  if (stderr_fd_ >= 0) ::close(stderr_fd_);
  // out_ goes last: its destructor removes the temporary ffmpeg was writing.
}

int VideoSink::wait_for_ffmpeg() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 1;
}

// Of what ffmpeg printed (it prints only errors: -loglevel error), the line that says why
// (output/video_check.hpp): a system error such as "No space left on device" wins over the
// summary line ffmpeg ends with.
std::string VideoSink::ffmpeg_message() const {
  if (stderr_fd_ < 0) return {};
  const off_t size = ::lseek(stderr_fd_, 0, SEEK_END);
  if (size <= 0) return {};
  const off_t from = size > 16384 ? size - 16384 : 0;
  std::string text(static_cast<std::size_t>(size - from), '\0');
  const ssize_t n = ::pread(stderr_fd_, text.data(), text.size(), from);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  return ffmpeg_reason(text);
}

void VideoSink::fail(const std::string& what, int status) {
  std::string message = ffmpeg_message();
  if (message.empty())
    message = status > 128 ? "killed by signal " + std::to_string(status - 128) : "exit status " + std::to_string(status);
  out_.reset();  // the temporary goes
  throw UserError(SourcePos{path_, 0}, what + " after " + std::to_string(frames_) + " frames: ffmpeg: " + message);
}

void VideoSink::stop_and_fail(const std::string& what) {
  if (stdin_fd_ >= 0) ::close(stdin_fd_), stdin_fd_ = -1;
  fail(what, pid_ > 0 ? wait_for_ffmpeg() : -1);
}

void VideoSink::write(int /*index*/, Image&& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw UserError(SourcePos{path_, 0}, "a frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                             " in a video of " + std::to_string(width_) + "x" + std::to_string(height_));
  if (stdin_fd_ < 0) throw UserError(SourcePos{path_, 0}, "the video was already finished");
  const char* data = reinterpret_cast<const char*>(frame.pixels.data());
  std::size_t left = frame.pixels.size();
  while (left > 0) {
    // A dead ffmpeg gives EPIPE; SIGPIPE stays blocked for this write only (cg/pipe_write.hpp).
    const ssize_t n = write_without_sigpipe(stdin_fd_, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      stop_and_fail(errno == EPIPE ? "the encoding stopped" : std::string("cannot feed ffmpeg (") + std::strerror(errno) + ")");
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
  last_ = std::move(frame);
}

void VideoSink::finish() {
  if (!out_) throw UserError(SourcePos{path_, 0}, "the video was already finished");
  ::close(stdin_fd_);
  stdin_fd_ = -1;
  const int status = wait_for_ffmpeg();
  if (status != 0) fail("the encoding failed", status);
  // ffmpeg can exit 0 having written a truncated file (a full disk): read back, it must be a
  // whole file of its container before it replaces anything (output/video_check.hpp).
  if (const std::string problem = incomplete_video(out_->descriptor(), kind_); !problem.empty()) {
    const std::string said = ffmpeg_message();
    out_.reset();  // the temporary goes
    throw UserError(SourcePos{path_, 0}, "the encoding failed after " + std::to_string(frames_) +
                                             " frames: ffmpeg exited with success but wrote " + problem +
                                             (said.empty() ? "" : "; ffmpeg: " + said));
  }
  // A FIFO or device cannot be read back: what ffmpeg said, if anything, is passed on.
  if (out_->in_place()) warning_ = ffmpeg_message();
  struct stat info {};
  if (::fstat(out_->descriptor(), &info) == 0) bytes_ = static_cast<std::uint64_t>(info.st_size);
  in_place_ = out_->in_place();
  out_->commit();
  out_.reset();
}

}  // namespace cg::output
