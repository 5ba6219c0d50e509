// The minimum of a changing array (the worst-element passes, GETMe's sequential pass). Internal.
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

namespace meshsmooth::detail {

/// The minimum of an array under point updates: a complete binary tree of minima over the leaves
/// (O(log E) per update, 16 bytes per element; an ordered set of (quality, element) cost 48 and
/// most of the finish pass's time on 10^6 elements).
class MinTree {
 public:
  MinTree() = default;
  explicit MinTree(const std::vector<double>& values) {
    while (leaves_ < values.size()) leaves_ *= 2;
    tree_.assign(2 * leaves_, 2.0);  // above every quality (all lie in [-1, 1])
    std::copy(values.begin(), values.end(), tree_.begin() + long(leaves_));
    for (size_t k = leaves_ - 1; k >= 1; --k) tree_[k] = std::min(tree_[2 * k], tree_[2 * k + 1]);
  }
  double min() const { return tree_[1]; }
  void set(size_t i, double value) {
    size_t k = leaves_ + i;
    tree_[k] = value;
    for (k /= 2; k >= 1; k /= 2) tree_[k] = std::min(tree_[2 * k], tree_[2 * k + 1]);
  }

 private:
  size_t leaves_ = 1;
  std::vector<double> tree_;
};

}  // namespace meshsmooth::detail
