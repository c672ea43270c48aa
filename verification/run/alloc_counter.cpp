// The global operator new/delete of the executable, counting bytes (alloc_counter.hpp). Every block carries
// its size in a 16-byte header in front of it (16 keeps malloc's alignment for the caller).
#include "alloc_counter.hpp"

#include <cstdlib>
#include <new>

namespace demsph::verification {
namespace {
HeapStats stats;
constexpr std::size_t kHeader = 16;

void* allocate(std::size_t n) {
  void* block = std::malloc(n + kHeader);
  if (!block) throw std::bad_alloc();
  *static_cast<std::size_t*>(block) = n;
  stats.live += n;
  if (stats.live > stats.peak) stats.peak = stats.live;
  ++stats.allocations;
  return static_cast<char*>(block) + kHeader;
}

void release(void* p) noexcept {
  if (!p) return;
  char* block = static_cast<char*>(p) - kHeader;
  stats.live -= *reinterpret_cast<std::size_t*>(block);
  std::free(block);
}
}  // namespace

const HeapStats& heapStats() { return stats; }

void resetPeak() {
  stats.peak = stats.live;
  stats.allocations = 0;
}

}  // namespace demsph::verification

void* operator new(std::size_t n) { return demsph::verification::allocate(n); }
void* operator new[](std::size_t n) { return demsph::verification::allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return demsph::verification::allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return demsph::verification::allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { demsph::verification::release(p); }
void operator delete[](void* p) noexcept { demsph::verification::release(p); }
void operator delete(void* p, std::size_t) noexcept { demsph::verification::release(p); }
void operator delete[](void* p, std::size_t) noexcept { demsph::verification::release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { demsph::verification::release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { demsph::verification::release(p); }
