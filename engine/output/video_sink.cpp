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

extern char** environ;

namespace cg::output {

namespace {

constexpr int kOutputFd = 3;  // ffmpeg's fd for the output: it opens /dev/fd/3

void ignore_sigpipe() {
  struct sigaction old {};
  if (sigaction(SIGPIPE, nullptr, &old) != 0 || (old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) return;
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, nullptr);
}

bool seekable(int fd) {
  struct stat info {};
  return ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode);
}

}  // namespace

std::string find_program(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + program;
    struct stat info {};
    if (::stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    start = end + 1;
  }
  return {};
}

VideoSink::VideoSink(const std::string& path, VideoKind kind, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  const std::string ffmpeg = find_program("ffmpeg");
  if (ffmpeg.empty())
    throw UserError(SourcePos{path, 0}, std::string("writing a video (") + video_description(kind) +
                                            ") needs the ffmpeg program, which is not on the PATH; install it "
                                            "(scripts/install-deps.sh does), or write PNG frames (--output NAME.png)");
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
  const int spawned = ::posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in[0]);
  if (spawned != 0) {
    ::close(in[1]);
    throw UserError(SourcePos{path, 0}, "cannot start " + ffmpeg + ": " + std::strerror(spawned));
  }
  pid_ = pid;
  stdin_fd_ = in[1];
  ignore_sigpipe();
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

// The last non-empty line ffmpeg printed (it prints only errors: -loglevel error).
std::string VideoSink::ffmpeg_message() const {
  if (stderr_fd_ < 0) return {};
  const off_t size = ::lseek(stderr_fd_, 0, SEEK_END);
  if (size <= 0) return {};
  const off_t from = size > 4096 ? size - 4096 : 0;
  std::string text(static_cast<std::size_t>(size - from), '\0');
  const ssize_t n = ::pread(stderr_fd_, text.data(), text.size(), from);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  const auto newline = text.find_last_of("\r\n");
  return newline == std::string::npos ? text : text.substr(newline + 1);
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
    const ssize_t n = ::write(stdin_fd_, data, left);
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
  struct stat info {};
  if (::fstat(out_->descriptor(), &info) == 0) bytes_ = static_cast<std::uint64_t>(info.st_size);
  in_place_ = out_->in_place();
  out_->commit();
  out_.reset();
}

}  // namespace cg::output
