// The bookkeeping of the worst-element passes (core/passes/finish.cpp,
// core/surface/surface_finish.cpp): which element to try next, and the mesh's current minimum
// quality. Internal.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/detail/min_tree.h"

namespace meshsmooth::detail {

/// The elements by current quality, worst first: an indexed binary heap over (quality, element),
/// each element in it at most once. Pushing an element that is in the heap moves it to its new
/// quality. Keys are unique, so the order in which elements come out does not depend on how the
/// heap was built or in which order they were pushed. Memory is fixed at 16 bytes per element:
/// a heap that took every push as a new entry grew to 368 MB on a fan of 8,000 triangles, where
/// each step of the finish pass's relaxation pushed all 8,000 again.
class WorstFirstQueue {
 public:
  /// Every element once, built in O(E).
  void fill(const std::vector<double>& quality) {
    heap_.resize(quality.size());
    position_.resize(quality.size());
    for (size_t e = 0; e < quality.size(); ++e) {
      heap_[e] = {quality[e], uint32_t(e)};
      position_[e] = uint32_t(e);
    }
    for (size_t k = heap_.size() / 2; k-- > 0;) sift_down(k);
  }
  /// Element e (< the size filled) at quality q: inserted, or moved if it is in already.
  void push(uint32_t e, double q) {
    if (position_[e] == kOut) {
      position_[e] = uint32_t(heap_.size());
      heap_.push_back({q, e});
      sift_up(heap_.size() - 1);
      return;
    }
    const size_t k = position_[e];
    const double old = heap_[k].quality;
    heap_[k].quality = q;
    if (q < old)
      sift_up(k);
    else
      sift_down(k);
  }
  bool empty() const { return heap_.empty(); }
  /// Takes the lowest element out (the queue must not be empty).
  uint32_t pop() {
    const uint32_t top = heap_.front().element;
    position_[top] = kOut;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_[0] = last;
      sift_down(0);
    }
    return top;
  }
  /// Takes every element out.
  void clear() {
    for (const Entry& x : heap_) position_[x.element] = kOut;
    heap_.clear();
  }

 private:
  static constexpr uint32_t kOut = 0xffffffffu;
  struct Entry {
    double quality;
    uint32_t element;
    bool operator<(const Entry& o) const {
      return quality != o.quality ? quality < o.quality : element < o.element;
    }
  };

  void place(size_t k, const Entry& x) {
    heap_[k] = x;
    position_[x.element] = uint32_t(k);
  }
  void sift_up(size_t k) {
    const Entry x = heap_[k];
    while (k > 0) {
      const size_t parent = (k - 1) / 2;
      if (!(x < heap_[parent])) break;
      place(k, heap_[parent]);
      k = parent;
    }
    place(k, x);
  }
  void sift_down(size_t k) {
    const Entry x = heap_[k];
    const size_t n = heap_.size();
    for (;;) {
      size_t child = 2 * k + 1;
      if (child >= n) break;
      if (child + 1 < n && heap_[child + 1] < heap_[child]) ++child;
      if (!(heap_[child] < x)) break;
      place(k, heap_[child]);
      k = child;
    }
    place(k, x);
  }

  std::vector<Entry> heap_;         ///< (quality, element) in heap order
  std::vector<uint32_t> position_;  ///< each element's place in heap_, kOut when not in it
};

}  // namespace meshsmooth::detail
