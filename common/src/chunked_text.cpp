#include "chunked_text.hpp"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "cg/bulk_memory.hpp"

namespace cg {

namespace {

// Worst-case bytes of one chunk. Big enough that a chunk's text (typically a third of this)
// goes to the file in one write, past OutputFile's 1 MiB buffer, without a copy.
constexpr std::size_t kChunkBytes = std::size_t{4} << 20;
// Chunks in flight: formatted or being formatted, not yet written.
constexpr std::size_t kSlots = 4;

// `count` items, `per_chunk` to a chunk (the last may hold fewer).
struct Chunking {
  std::size_t count, per_chunk, chunks;

  Chunking(std::size_t items, std::size_t max_item_bytes)
      : count(items), per_chunk(std::max<std::size_t>(1, kChunkBytes / max_item_bytes)),
        chunks((count + per_chunk - 1) / per_chunk) {}
  // The items [begin, end) of chunk `chunk`.
  std::pair<std::size_t, std::size_t> range(std::size_t chunk) const {
    const std::size_t begin = chunk * per_chunk;
    return {begin, std::min(begin + per_chunk, count)};
  }
};

// One chunk after another through one buffer, on this thread.
void write_serially(OutputFile& file, const Chunking& c, std::size_t max_item_bytes, const ChunkFormat& format) {
  BulkBuffer buffer(std::min(c.count, c.per_chunk) * max_item_bytes);
  for (std::size_t chunk = 0; chunk < c.chunks; ++chunk) {
    const auto [begin, end] = c.range(chunk);
    const char* stop = format(buffer.data(), begin, end);
    file.put(std::string_view(buffer.data(), static_cast<std::size_t>(stop - buffer.data())));
  }
}

struct Slot {
  BulkBuffer buffer;
  std::size_t length = 0;
  bool ready = false;  // holds chunk next_to_write (mod kSlots), formatted
};

// Chunks formatted into a ring of slots by a helper thread and by the writing thread, which
// writes them in order. Chunk k may be formatted once chunk k - slots has been written (its slot
// is then free). The members from mutex_ on are guarded by it.
class ChunkPipeline {
 public:
  ChunkPipeline(const Chunking& c, std::size_t max_item_bytes, const ChunkFormat& format)
      : chunking_(c), format_(format), slots_(std::min(kSlots, c.chunks)) {
    for (Slot& s : slots_) s.buffer = BulkBuffer(c.per_chunk * max_item_bytes);
  }

  // Writes every chunk to `file`; rethrows the first error of either thread, after both stop.
  void run(OutputFile& file) {
    std::thread helper([this] { help(); });
    try {
      write_in_order(file);
    } catch (...) {
      stop(helper);
      throw;
    }
    stop(helper);
    if (helper_error_) std::rethrow_exception(helper_error_);
  }

 private:
  bool can_format() const {
    return next_to_format_ < chunking_.chunks && next_to_format_ < next_to_write_ + slots_.size();
  }

  // Formats one chunk; called with the lock held, returns with it held.
  void format_one(std::unique_lock<std::mutex>& lock) {
    const std::size_t chunk = next_to_format_++;
    Slot& slot = slots_[chunk % slots_.size()];
    lock.unlock();
    const auto [begin, end] = chunking_.range(chunk);
    const char* stop = format_(slot.buffer.data(), begin, end);
    lock.lock();
    slot.length = static_cast<std::size_t>(stop - slot.buffer.data());
    slot.ready = true;
    changed_.notify_all();
  }

  // The helper thread: formats whichever chunk is free until all are taken or the run stops.
  void help() {
    std::unique_lock lock(mutex_);
    try {
      while (true) {
        changed_.wait(lock, [&] { return abandon_ || next_to_format_ >= chunking_.chunks || can_format(); });
        if (abandon_ || next_to_format_ >= chunking_.chunks) return;
        format_one(lock);
      }
    } catch (...) {
      helper_error_ = std::current_exception();
      abandon_ = true;
      changed_.notify_all();
    }
  }

  // This thread: writes the next chunk once it is ready, and formats one itself while it is not.
  void write_in_order(OutputFile& file) {
    std::unique_lock lock(mutex_);
    while (next_to_write_ < chunking_.chunks && !abandon_) {
      Slot& slot = slots_[next_to_write_ % slots_.size()];
      if (slot.ready) {
        lock.unlock();
        file.put(std::string_view(slot.buffer.data(), slot.length));
        lock.lock();
        slot.ready = false;
        ++next_to_write_;
        changed_.notify_all();
      } else if (can_format()) {
        format_one(lock);
      } else {
        changed_.wait(lock);
      }
    }
  }

  // Tells the helper to stop, and waits for it.
  void stop(std::thread& helper) {
    {
      std::lock_guard guard(mutex_);
      abandon_ = true;
    }
    changed_.notify_all();
    helper.join();
  }

  const Chunking chunking_;
  const ChunkFormat& format_;
  std::vector<Slot> slots_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t next_to_format_ = 0, next_to_write_ = 0;
  std::exception_ptr helper_error_;
  bool abandon_ = false;
};

}  // namespace

void write_chunked(OutputFile& file, std::size_t count, std::size_t max_item_bytes, const ChunkFormat& format) {
  if (count == 0) return;
  const Chunking chunking(count, max_item_bytes);
  if (chunking.chunks < 2 || std::thread::hardware_concurrency() < 2)
    return write_serially(file, chunking, max_item_bytes, format);
  ChunkPipeline(chunking, max_item_bytes, format).run(file);
}

}  // namespace cg
