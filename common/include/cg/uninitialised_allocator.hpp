#pragma once
// std::allocator that default-initialises instead of value-initialising: a
// std::vector<char, UninitialisedAllocator<char>>(n) is not zeroed, so its pages are touched
// (and, on these VMs, paid for at 12-18 us each) only as they are written.
#include <memory>
#include <utility>

namespace cg {

template <typename T>
struct UninitialisedAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}

  template <typename U>
  void construct(U* p) noexcept(noexcept(::new (static_cast<void*>(p)) U)) {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace cg
