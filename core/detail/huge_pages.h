// Large arrays on transparent huge pages. On the machines meshsmooth runs on, first touching a
// fresh 4 KiB page costs microseconds (a million-element mesh is about 70 MB, 18,000 pages: a
// fifth of a second of page faults when loading); one 2 MiB page replaces 512 of them. Linux with
// transparent huge pages in "madvise" mode (the Debian default) only uses them where asked.
#pragma once
#include <cstddef>
#include <vector>

namespace meshsmooth {

/// Asks the kernel to back the whole 2 MiB pages inside [data, data + bytes) with huge pages.
/// Advice only: a no-op where unsupported, for ranges under 2 MiB, and when it fails. Call it
/// before the memory is first written. Cost: one system call.
void advise_huge_pages(const void* data, size_t bytes);

/// Reserves room for `n` elements in `v` and advises huge pages for it, so that a following
/// resize() or fill touches few pages. `v`'s contents are kept.
template <class T>
void reserve_on_huge_pages(std::vector<T>& v, size_t n) {
  if (n <= v.capacity()) return;  // already allocated (and maybe touched): nothing to gain
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
}

}  // namespace meshsmooth
