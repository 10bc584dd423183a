#pragma once
// Buffered output to a file that appears only when complete, and never replaces what it must not.
//  - A regular file (or a new name) is written to a temporary beside it and renamed into place by
//    commit(); destroyed without commit(), the temporary is removed, so a failed run never leaves
//    a half-written output and an existing file is replaced only by a whole one. A symbolic link
//    to a regular file keeps being a link: the file it points to is the one replaced.
//  - A character device or a named pipe (FIFO), or a link to one, is written in place: it is never
//    replaced by a regular file, and its write errors (ENOSPC from /dev/full) are reported. A FIFO
//    without a reader is refused rather than waited on.
//  - A folder, a block device or a socket is refused.
//  - The temporary is an unnamed file in the output's folder (O_TMPFILE), named only once it is
//    complete, just before the rename: a process killed while writing (SIGKILL, a crash, the OOM
//    killer) leaves nothing. Where the file system has no unnamed files (or /proc is missing) it
//    is named from the start. Its name is ".<start of the name>.tmp-XXXXXX", cut so that it fits
//    wherever the output's name fits (a 255-byte name gets a 255-byte temporary).
//  - A replaced file is a new file (a new inode) with the old one's permissions: other hard links
//    to the old file keep the old content, as with any replacement that is atomic.
//  - SIGTERM, SIGINT and SIGHUP remove every temporary still open, then end the process as the
//    signal would have. The handlers are installed the first time an output is opened, except
//    for a signal the process was started ignoring (nohup) or that already has a handler; such a
//    handler calls remove_output_temporaries() itself.
// Safe to use from several threads at once, one OutputFile per thread.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cg/uninitialised_allocator.hpp"

namespace cg {

class OutputFile {
 public:
  // Throws UserError naming `path` when it cannot be written (see above).
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void put(std::string_view text);
  void put(char c) {
    if (used_ == buffer_.size()) flush();
    buffer_[used_++] = c;
  }
  // Text that reads back to the same float (see float_text.hpp); "-0" is written as "0".
  void put_float(float value);
  void put_uint(std::uint64_t value);

  // Flushes and closes the temporary (a device or FIFO: the output itself): every failure the
  // content can cause (a full disk, a pipe's reader that quit) happens here, and throws
  // UserError as commit() does. Nothing is replaced yet: a set of files (a .gltf, its .bin and
  // images) completes every part first, then commits them, so a failure replaces none.
  // Nothing more may be put() after it.
  void complete();
  // complete() if not yet done, then renames into place; throws UserError on any I/O failure
  // (the first failed write's reason: "write failed: No space left on device").
  void commit();
  std::uint64_t bytes_written() const { return written_ + used_; }
  const std::string& path() const { return path_; }
  // True when the output is a device or FIFO written in place (no temporary, no rename).
  bool in_place() const { return in_place_; }
  // The open file's descriptor, for another program that writes the content itself (the
  // engine's ffmpeg opens /dev/fd/N): such bytes and put()'s must not be mixed. commit() still
  // puts the file in place, and destruction without it still removes it.
  int descriptor() const { return fd_; }

 private:
  void flush();
  void ensure(std::size_t room) {
    if (buffer_.size() - used_ < room) flush();
  }
  void write_out(const char* data, std::size_t size);
  void discard();
  // Gives the temporary a fresh name: creates it with `open_flags`, or with 0 links the unnamed
  // open file under it. Returns 0 or the errno of the last attempt.
  int create_named_temporary(int open_flags);
  // Closes the unnamed file's descriptor, reporting its error (or `error`, when already failed),
  // and keeps the file open through a duplicate in fd_ (-1 after an error). Returns the errno.
  int close_keeping_open(int error);
  // What complete() does; with `may_take_final_name` (commit(), never a set's complete()) an
  // unnamed file whose final name is free is linked under it at once, and true is returned.
  bool finish_writing(bool may_take_final_name);
  // Links the unnamed file under its final name when that name is free: the file appears whole,
  // with no temporary name ever; true when done (the output is then closed).
  bool name_unnamed_as_final();

  std::string path_;
  int fd_ = -1;
  bool in_place_ = false;
  bool complete_ = false;    // complete() succeeded: only the rename is left
  int dir_fd_ = -1;          // the temporary's folder (temp-and-rename only)
  std::string temp_name_;    // within dir_fd_; empty while the temporary is unnamed
  bool unnamed_ = false;     // the temporary is an O_TMPFILE file until commit() names it
  long name_max_ = 255;      // of dir_fd_'s folder
  std::string final_name_;   // within dir_fd_: the file that commit() replaces
  int cleanup_slot_ = -1;    // this temporary's entry for the signal handlers
  std::vector<char, UninitialisedAllocator<char>> buffer_;  // not zeroed: pages fault as used
  std::size_t used_ = 0;
  std::uint64_t written_ = 0;
  int write_errno_ = 0;      // the first failed write's errno; later writes are skipped
};

// Refuses, before any work is done, an output name that cannot be written: an existing folder (or
// a name ending in '/'), a block device, a socket, a folder that does not exist. Throws UserError
// naming `path`. OutputFile checks the same when it opens; this lets a program refuse early (or
// before it changes the name, as the generator's --indexed does).
void check_output_path(const std::string& path);

// Removes the temporaries of every OutputFile still open. Async-signal-safe: for a program's own
// signal handlers (see above). An OutputFile whose temporary was removed fails its commit().
void remove_output_temporaries();

}  // namespace cg
