#pragma once
// Internal to cg_common's model writers: text of many items formatted in chunks on two threads
// and written in order.
#include <cstddef>
#include <functional>

#include "cg/output_file.hpp"

namespace cg {

// format(out, begin, end) writes the text of items [begin, end) at `out` and returns its end. It
// writes at most max_item_bytes per item, and is called from two threads at once (on different
// ranges), so it must only read shared data.
using ChunkFormat = std::function<char*(char* out, std::size_t begin, std::size_t end)>;

// Writes the text of items [0, count) to `file`, in item order: the same bytes as formatting them
// one after another. Runs of several chunks are formatted by this thread and one helper thread
// (where the machine has two cores), taking the next chunk as each becomes free, while this
// thread also writes the finished chunks in order; memory stays at a few chunks.
void write_chunked(OutputFile& file, std::size_t count, std::size_t max_item_bytes, const ChunkFormat& format);

}  // namespace cg
