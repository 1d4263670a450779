#include "core/large_pages.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>

namespace freeflight {

namespace {
std::size_t small_page() {
  static const std::size_t bytes = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  return bytes;
}
// MADV_POPULATE_WRITE (Linux 5.14), by its number where the C library's headers predate it.
#ifdef MADV_POPULATE_WRITE
constexpr int populate_write = MADV_POPULATE_WRITE;
#else
constexpr int populate_write = 23;
#endif
std::atomic<std::size_t> mapped_now{0};
std::size_t mapped_length(std::size_t bytes) {
  return (bytes + small_page() - 1) / small_page() * small_page();
}
}  // namespace

void* map_large_pages(std::size_t bytes) {
  const std::size_t len = mapped_length(bytes);
  void* p = nullptr;
  if (bytes < huge_page_bytes) {
    p = mmap(nullptr, len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
  } else {
    // Map a huge page more than needed and unmap the ends, so that the kept range starts on a huge page.
    void* base =
        mmap(nullptr, len + huge_page_bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (base == MAP_FAILED) throw std::bad_alloc();
    const auto b = reinterpret_cast<std::uintptr_t>(base);
    const std::uintptr_t a = (b + huge_page_bytes - 1) / huge_page_bytes * huge_page_bytes;
    if (a > b) munmap(base, a - b);
    const std::uintptr_t tail = b + len + huge_page_bytes - (a + len);
    if (tail > 0) munmap(reinterpret_cast<void*>(a + len), tail);
    p = reinterpret_cast<void*>(a);
    // Huge pages for the whole ones only: the last part of the array stays in small pages, so that a
    // touched array holds no more memory than its size (advice only: refused or ignored, the memory is
    // the same).
    madvise(p, len / huge_page_bytes * huge_page_bytes, MADV_HUGEPAGE);
  }
  // Advice too: a kernel before 5.14 refuses it, and the pages then fault in on first touch as before.
  madvise(p, len, populate_write);
  mapped_now.fetch_add(len, std::memory_order_relaxed);
  return p;
}

void release_large_pages(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  munmap(p, mapped_length(bytes));
  mapped_now.fetch_sub(mapped_length(bytes), std::memory_order_relaxed);
}

std::size_t large_pages_mapped_bytes() { return mapped_now.load(std::memory_order_relaxed); }

}  // namespace freeflight
