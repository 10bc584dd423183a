#include "cg/bulk_memory.hpp"

#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace cg {

namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
}  // namespace

void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (!data || bytes < kBulkBytes) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data, (void)bytes;
#endif
}

BulkBuffer::BulkBuffer(std::size_t bytes) : size_(bytes) {
  if (bytes == 0) return;
  char* p = nullptr;
  if (bytes >= kHugePage) {
    const std::size_t rounded = (bytes + kHugePage - 1) & ~(kHugePage - 1);
    p = static_cast<char*>(std::aligned_alloc(kHugePage, rounded));
    if (p) advise_huge_pages(p, rounded);
  } else {
    p = static_cast<char*>(std::malloc(bytes));
  }
  if (!p) throw std::bad_alloc();
  data_.reset(p);
}

void BulkBuffer::Free::operator()(char* p) const { std::free(p); }

void* map_block(std::size_t bytes) {
#if defined(__linux__)
  void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  return p;
#else
  return ::operator new(bytes);
#endif
}

void unmap_block(void* block, std::size_t bytes) {
#if defined(__linux__)
  ::munmap(block, bytes);
#else
  (void)bytes;
  ::operator delete(block);
#endif
}

}  // namespace cg
