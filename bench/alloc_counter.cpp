// A counting global allocator for the benchmark binary: live and peak heap bytes, so a benchmark
// can report the peak memory of a run beyond what was allocated before it (getrusage's
// ru_maxrss only ever grows over the process's life, so it cannot isolate one benchmark).
#include "bench/alloc_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long long> g_live{0}, g_peak{0};

void* counted_alloc(std::size_t size) {
  // A header in front of each block remembers its size for operator delete.
  void* raw = std::malloc(size + 16);
  if (!raw) throw std::bad_alloc();
  *static_cast<std::size_t*>(raw) = size;
  const long long live = g_live.fetch_add((long long)size) + (long long)size;
  long long peak = g_peak.load();
  while (live > peak && !g_peak.compare_exchange_weak(peak, live)) {
  }
  return static_cast<char*>(raw) + 16;
}

void counted_free(void* p) noexcept {
  if (!p) return;
  void* raw = static_cast<char*>(p) - 16;
  g_live.fetch_sub((long long)*static_cast<std::size_t*>(raw));
  std::free(raw);
}
}  // namespace

void* operator new(std::size_t size) {
  return counted_alloc(size);
}
void* operator new[](std::size_t size) {
  return counted_alloc(size);
}
void operator delete(void* p) noexcept {
  counted_free(p);
}
void operator delete[](void* p) noexcept {
  counted_free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  counted_free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  counted_free(p);
}

namespace meshsmooth::bench {
long long heap_live_bytes() {
  return g_live.load();
}
long long heap_peak_bytes() {
  return g_peak.load();
}
void reset_heap_peak() {
  g_peak.store(g_live.load());
}
}  // namespace meshsmooth::bench
