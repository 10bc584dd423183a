#include "chunked_text.hpp"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <string_view>
#include <thread>
#include <vector>

#include "cg/bulk_memory.hpp"

namespace cg {

namespace {

// Worst-case bytes of one chunk. Big enough that a chunk's text (typically a third of this)
// goes to the file in one write, past OutputFile's 1 MiB buffer, without a copy.
constexpr std::size_t kChunkBytes = std::size_t{4} << 20;
// Chunks in flight: formatted or being formatted, not yet written.
constexpr std::size_t kSlots = 4;

struct Slot {
  BulkBuffer buffer;
  std::size_t length = 0;
  bool ready = false;  // holds chunk next_to_write (mod kSlots), formatted
};

}  // namespace

void write_chunked(OutputFile& file, std::size_t count, std::size_t max_item_bytes, const ChunkFormat& format) {
  if (count == 0) return;
  const std::size_t per_chunk = std::max<std::size_t>(1, kChunkBytes / max_item_bytes);
  const std::size_t chunks = (count + per_chunk - 1) / per_chunk;
  auto range = [&](std::size_t chunk) {
    const std::size_t begin = chunk * per_chunk;
    return std::pair{begin, std::min(begin + per_chunk, count)};
  };

  if (chunks < 2 || std::thread::hardware_concurrency() < 2) {
    BulkBuffer buffer(std::min(count, per_chunk) * max_item_bytes);
    for (std::size_t c = 0; c < chunks; ++c) {
      const auto [begin, end] = range(c);
      const char* stop = format(buffer.data(), begin, end);
      file.put(std::string_view(buffer.data(), static_cast<std::size_t>(stop - buffer.data())));
    }
    return;
  }

  std::vector<Slot> slots(std::min(kSlots, chunks));
  for (Slot& s : slots) s.buffer = BulkBuffer(per_chunk * max_item_bytes);
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t next_to_format = 0, next_to_write = 0;
  std::exception_ptr helper_error;
  bool abandon = false;

  // Chunk k may be formatted once chunk k - slots has been written (its slot is then free).
  auto can_format = [&] { return next_to_format < chunks && next_to_format < next_to_write + slots.size(); };
  // Formats one chunk; called with the lock held, returns with it held.
  auto format_one = [&](std::unique_lock<std::mutex>& lock) {
    const std::size_t chunk = next_to_format++;
    Slot& slot = slots[chunk % slots.size()];
    lock.unlock();
    const auto [begin, end] = range(chunk);
    const char* stop = format(slot.buffer.data(), begin, end);
    lock.lock();
    slot.length = static_cast<std::size_t>(stop - slot.buffer.data());
    slot.ready = true;
    changed.notify_all();
  };

  std::thread helper([&] {
    std::unique_lock lock(mutex);
    try {
      while (true) {
        changed.wait(lock, [&] { return abandon || next_to_format >= chunks || can_format(); });
        if (abandon || next_to_format >= chunks) return;
        format_one(lock);
      }
    } catch (...) {
      helper_error = std::current_exception();
      abandon = true;
      changed.notify_all();
    }
  });

  try {
    std::unique_lock lock(mutex);
    while (next_to_write < chunks && !abandon) {
      Slot& slot = slots[next_to_write % slots.size()];
      if (slot.ready) {
        lock.unlock();
        file.put(std::string_view(slot.buffer.data(), slot.length));
        lock.lock();
        slot.ready = false;
        ++next_to_write;
        changed.notify_all();
      } else if (can_format()) {
        format_one(lock);
      } else {
        changed.wait(lock);
      }
    }
  } catch (...) {
    {
      std::lock_guard guard(mutex);
      abandon = true;
    }
    changed.notify_all();
    helper.join();
    throw;
  }
  {
    std::lock_guard guard(mutex);
    abandon = true;
  }
  changed.notify_all();
  helper.join();
  if (helper_error) std::rethrow_exception(helper_error);
}

}  // namespace cg
