#pragma once
// An allocator for large arrays that are filled once (the Refiner's set-up):
// a block of 2 MB or more is aligned to 2 MB and offered to the kernel for
// transparent huge pages, so filling it costs one page fault per 2 MB rather
// than one per 4 KB. On a virtual machine the faults are otherwise most of a
// set-up's time. Smaller blocks, and systems without madvise, get ordinary
// memory.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace squashpose {

inline constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;

template <typename T>
struct HugePageAllocator {
  using value_type = T;

  HugePageAllocator() noexcept = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    // Room for the rounding up to whole huge pages within an object's largest size.
    constexpr std::size_t kLargest = static_cast<std::size_t>(PTRDIFF_MAX) - kHugePageBytes;
    if (n > kLargest / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePageBytes) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    void* block = std::aligned_alloc(kHugePageBytes, rounded);
    if (!block) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    ::madvise(block, rounded, MADV_HUGEPAGE);  // advice only: without it, ordinary pages
#endif
    return static_cast<T*>(block);
  }

  void deallocate(T* block, std::size_t n) noexcept {
    if (n * sizeof(T) < kHugePageBytes)
      ::operator delete(block);
    else
      std::free(block);
  }

  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

/// A std::vector whose large blocks are on huge pages.
template <typename T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace squashpose
