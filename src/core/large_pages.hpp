#pragma once
// Storage for the large arrays of a run (fields, metrics, the implicit operator) in transparent huge
// pages where the kernel offers them on request (`madvise` mode, as on this project's Debian machines).
// A 4 KiB page costs one fault on first touch, about 5 us in a virtual machine: a run of 75 MB spent
// 15 % of its time in them (the peer ramp, 0.64 s). A 2 MiB page is one fault for 512. Where the kernel
// gives huge pages always or never, the advice changes nothing; the memory is the same either way.
//
// Arrays of at least huge_page_bytes are mapped on their own, starting on a huge page, their whole huge
// pages advised as such and the rest in small pages (no memory held beyond the array's size). Every
// mapped array (from mapped_array_bytes on) is populated at once (MADV_POPULATE_WRITE): one system call
// instead of a fault per page on first touch, which in this virtual machine cost more than zeroing the
// memory (40 % of a one-step run of the peer ramp). Every array is zero-filled on construction anyway,
// so this holds no memory that would not be touched. Smaller arrays come from operator new.

#include <cstddef>
#include <new>
#include <vector>

namespace freeflight {

inline constexpr std::size_t huge_page_bytes = std::size_t(2) << 20;
inline constexpr std::size_t mapped_array_bytes = std::size_t(256) << 10;

// Under AddressSanitizer every array comes from operator new, where its bounds are checked.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool map_large_arrays = false;
#else
inline constexpr bool map_large_arrays = true;
#endif

// `bytes` of zeroed, populated memory; from huge_page_bytes on it starts on a huge page and its whole huge
// pages are advised to the kernel as such (throws std::bad_alloc when the mapping fails); release with
// release_large_pages(p, bytes).
void* map_large_pages(std::size_t bytes);
void release_large_pages(void* p, std::size_t bytes) noexcept;
// The bytes mapped by map_large_pages and not yet released (the heap's statistics do not see them).
std::size_t large_pages_mapped_bytes();

template <class T>
struct LargePageAllocator {
  using value_type = T;
  LargePageAllocator() = default;
  template <class U>
  LargePageAllocator(const LargePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (map_large_arrays && bytes >= mapped_array_bytes) return static_cast<T*>(map_large_pages(bytes));
    return static_cast<T*>(::operator new(bytes, std::align_val_t(alignof(T))));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (map_large_arrays && bytes >= mapped_array_bytes)
      release_large_pages(p, bytes);
    else
      ::operator delete(p, std::align_val_t(alignof(T)));
  }
  template <class U>
  friend bool operator==(const LargePageAllocator&, const LargePageAllocator<U>&) noexcept {
    return true;
  }
};

// The vector type of the run's large arrays.
template <class T>
using LargeVector = std::vector<T, LargePageAllocator<T>>;

}  // namespace freeflight
