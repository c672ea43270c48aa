// The global operator new/delete of the executable, counting bytes (alloc_counter.hpp). Every block carries
// its size in a 16-byte header in front of it (16 keeps malloc's alignment for the caller).
#include "alloc_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace demsph::verification {
namespace {
// Atomic: the solver's loops allocate on OpenMP threads too.
std::atomic<std::size_t> live{0}, peak{0}, allocations{0};
constexpr std::size_t kHeader = 16;

void* allocate(std::size_t n) {
  void* block = std::malloc(n + kHeader);
  if (!block) throw std::bad_alloc();
  *static_cast<std::size_t*>(block) = n;
  const std::size_t now = live.fetch_add(n, std::memory_order_relaxed) + n;
  std::size_t high = peak.load(std::memory_order_relaxed);
  while (now > high && !peak.compare_exchange_weak(high, now, std::memory_order_relaxed)) {
  }
  allocations.fetch_add(1, std::memory_order_relaxed);
  return static_cast<char*>(block) + kHeader;
}

void release(void* p) noexcept {
  if (!p) return;
  char* block = static_cast<char*>(p) - kHeader;
  live.fetch_sub(*reinterpret_cast<std::size_t*>(block), std::memory_order_relaxed);
  std::free(block);
}
}  // namespace

HeapStats heapStats() {
  return HeapStats{live.load(std::memory_order_relaxed), peak.load(std::memory_order_relaxed),
                   allocations.load(std::memory_order_relaxed)};
}

void resetPeak() {
  peak.store(live.load(std::memory_order_relaxed), std::memory_order_relaxed);
  allocations.store(0, std::memory_order_relaxed);
}

}  // namespace demsph::verification

void* operator new(std::size_t n) {
  return demsph::verification::allocate(n);
}
void* operator new[](std::size_t n) {
  return demsph::verification::allocate(n);
}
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
void operator delete(void* p) noexcept {
  demsph::verification::release(p);
}
void operator delete[](void* p) noexcept {
  demsph::verification::release(p);
}
void operator delete(void* p, std::size_t) noexcept {
  demsph::verification::release(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  demsph::verification::release(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  demsph::verification::release(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  demsph::verification::release(p);
}
