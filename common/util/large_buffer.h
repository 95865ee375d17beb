#pragma once
// Storage for image-sized arrays (tens of MB), backed by transparent huge
// pages. A fresh 4 KiB page faults on first touch; where page faults are dear
// (measured on the 2-core CI machines, a virtual machine: 48 MB value-
// initialised in 110 ms, 4 ms with 2 MiB pages) that fault-in costs more than
// the work that fills the array. Blocks of at least kHugePageBytes are
// aligned to it and advised MADV_HUGEPAGE (Linux madvise(2)), which the
// kernel honours in its default "madvise" THP mode and ignores where THP is
// off; smaller blocks come from the ordinary heap.
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace duo {

inline constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  explicit HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePageBytes) {
      if (void* p = std::malloc(bytes)) return static_cast<T*>(p);
      throw std::bad_alloc();
    }
    const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    void* p = std::aligned_alloc(kHugePageBytes, rounded);
    if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE);  // advice only: on failure the pages stay small
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

// A float array for image planes and interleaved pixels.
using FloatBuffer = std::vector<float, HugePageAllocator<float>>;

}  // namespace duo
