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
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace duo {

inline constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;

// Zeroed = false: elements made without a value are left uninitialised
// (default-initialised), for scratch arrays every element of which is
// written before it is read; a fresh page is zeroed by the kernel anyway, and
// a second pass of zeros over it costs as much again.
template <class T, bool Zeroed = true>
struct HugePageAllocator {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = HugePageAllocator<U, Zeroed>;
  };
  HugePageAllocator() = default;
  template <class U>
  explicit HugePageAllocator(const HugePageAllocator<U, Zeroed>&) noexcept {}

  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    if constexpr (!Zeroed && sizeof...(Args) == 0)
      ::new (static_cast<void*>(p)) U;
    else
      ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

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
  bool operator==(const HugePageAllocator<U, Zeroed>&) const noexcept {
    return true;
  }
};

// A float array for image planes and interleaved pixels, zero-initialised.
using FloatBuffer = std::vector<float, HugePageAllocator<float>>;
// The same for scratch planes that are written in full before they are read:
// resize() leaves new elements uninitialised.
using ScratchFloats = std::vector<float, HugePageAllocator<float, false>>;

}  // namespace duo
