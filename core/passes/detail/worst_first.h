// The bookkeeping of the worst-element passes (core/passes/finish.cpp,
// core/surface/surface_finish.cpp): which element to try next, and the mesh's current minimum
// quality. Internal.
#pragma once
#include <algorithm>
#include <cstdint>
#include <functional>
#include <queue>
#include <vector>

#include "core/detail/min_tree.h"

namespace ms::detail {

/// The elements by current quality, worst first. An element whose quality changed is pushed
/// again under a new version; its older entries are stale and skipped when they surface. Entries
/// are ordered by (quality, element), so the order in which they come out does not depend on how
/// the heap was built or in which order they were pushed.
class WorstFirstQueue {
 public:
  /// Every element once, built in O(E) into storage sized for the pushes that follow (a quarter
  /// more), not grown by doubling: 16 bytes an entry is a pass's largest array.
  void fill(const std::vector<double>& quality) {
    heap_ = Heap();  // the old entries go before the new ones are allocated
    version_.resize(quality.size(), 0);
    std::vector<Entry> entries;
    entries.reserve(quality.size() + quality.size() / 4 + 16);
    for (size_t e = 0; e < quality.size(); ++e)
      entries.push_back({quality[e], uint32_t(e), ++version_[e]});
    heap_ = Heap(std::greater<Entry>(), std::move(entries));
  }
  /// Element e again, at its new quality q (its older entries go stale).
  void push(uint32_t e, double q) { heap_.push({q, e, ++version_[e]}); }
  bool empty() const { return heap_.empty(); }
  /// Takes the lowest entry out; true, with *element set, when it is current.
  bool pop(uint32_t* element) {
    const Entry top = heap_.top();
    heap_.pop();
    *element = top.element;
    return top.version == version_[top.element];
  }
  /// Frees the entries (the versions stay: a later fill() keeps counting from them).
  void clear() { heap_ = Heap(); }

 private:
  struct Entry {
    double quality;
    uint32_t element;
    uint32_t version;
    bool operator>(const Entry& o) const {
      return quality != o.quality ? quality > o.quality : element > o.element;
    }
  };
  using Heap = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;
  Heap heap_;
  std::vector<uint32_t> version_;
};

}  // namespace ms::detail
