#pragma once
// Writing into a pipe or FIFO whose reader may quit, without SIGPIPE ending the program.
// A write to a pipe nobody reads raises SIGPIPE, whose default action ends the process with
// status 141 and no message. Instead of ignoring SIGPIPE for the whole process, each write
// blocks it in the writing thread only, takes back the SIGPIPE that write raised (it is
// directed at that thread; the kernel raises it also for a write the reader's quitting cut
// short), and restores the thread's mask: the caller sees EPIPE (on its next write, after a
// short one) and reports it ("write failed: Broken pipe"); a SIGPIPE that was already pending
// stays pending.
#include <sys/types.h>

#include <cstddef>

namespace cg {

// write(2) as above: returns what write returned, with errno set as it set it.
ssize_t write_without_sigpipe(int fd, const void* data, std::size_t size);

}  // namespace cg
