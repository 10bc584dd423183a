#pragma once
// Large buffers that are filled once, front to back (meshes of millions of vertices, chunks of
// model text). On the VMs this project runs on, the first touch of each 4 KiB page costs 12 to
// 18 us, so filling 56 MB costs about 250 ms in page faults alone; backed by 2 MiB pages (Linux
// transparent huge pages, asked for with madvise) the same fill costs about 15 ms.
//
// Advice only: contents and behaviour never change, and where the kernel declines (THP off,
// another OS) nothing happens. Buffers under kBulkBytes are left alone.
#include <cstddef>
#include <memory>
#include <vector>

namespace cg {

inline constexpr std::size_t kBulkBytes = std::size_t{4} << 20;

// Advises the kernel to back the 2 MiB-aligned pages inside [data, data + bytes) with huge pages.
void advise_huge_pages(const void* data, std::size_t bytes);

// v.reserve(n), with the new storage advised as above when it is large.
template <typename T>
void reserve_bulk(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

// An uninitialised byte buffer of a fixed size; from 2 MiB up it is 2 MiB-aligned, rounded up to
// whole 2 MiB pages and advised, so that every page of it can be a huge one.
class BulkBuffer {
 public:
  BulkBuffer() = default;
  explicit BulkBuffer(std::size_t bytes);
  char* data() const { return data_.get(); }
  std::size_t size() const { return size_; }

 private:
  struct Free {
    void operator()(char* p) const;
  };
  std::unique_ptr<char, Free> data_;
  std::size_t size_ = 0;
};

}  // namespace cg

namespace cg {

// Blocks of at least this size come from MappedAllocator's own mappings.
inline constexpr std::size_t kMappedBytes = std::size_t{64} << 10;

void* map_block(std::size_t bytes);              // throws std::bad_alloc
void unmap_block(void* block, std::size_t bytes);

// A std::allocator for long-lived arrays that are rewritten every frame (the frame's draw list,
// the world matrices): blocks of kMappedBytes or more are mapped from the kernel on their own
// instead of taken from the brk heap. Held there, they would fill the free space that scene
// loading leaves in the heap, where the GL driver otherwise recycles its per-frame memory; the
// driver's blocks then cycle at the heap's top, which glibc trims and the next frame faults in
// again (bench/results/render.md, models5000).
template <typename T>
struct MappedAllocator {
  using value_type = T;
  MappedAllocator() = default;
  template <typename U>
  MappedAllocator(const MappedAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= kMappedBytes) return static_cast<T*>(map_block(bytes));
    return static_cast<T*>(::operator new(bytes));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= kMappedBytes) unmap_block(p, bytes);
    else ::operator delete(p);
  }
  template <typename U>
  bool operator==(const MappedAllocator<U>&) const noexcept {
    return true;
  }
};

template <typename T>
using MappedVector = std::vector<T, MappedAllocator<T>>;

}  // namespace cg
