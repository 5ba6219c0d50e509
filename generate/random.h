// A seeded random source whose output is identical on every platform: std::mt19937_64 is fully
// specified by the standard, but std::uniform_real_distribution and friends are not (libstdc++ and
// libc++ give different numbers), so the distributions here are written out with plain arithmetic.
#pragma once
#include <cstdint>
#include <random>

#include "core/mesh/geometry.h"

namespace meshsmooth {

class SeededRandom {
 public:
  explicit SeededRandom(uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1): the top 53 bits of one 64-bit draw, scaled by 2^-53.
  double uniform() { return double(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Uniform integer in [0, n), n > 0, without modulo bias (rejection of the incomplete range).
  uint64_t below(uint64_t n) {
    const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    uint64_t x;
    do x = engine_();
    while (x >= limit);
    return x % n;
  }
  /// Uniform in the unit disc (rejection from the square: only +, *, compare, so bit-exact).
  Vec2 in_unit_disc() {
    for (;;) {
      Vec2 v{uniform(-1.0, 1.0), uniform(-1.0, 1.0)};
      if (dot(v, v) <= 1.0) return v;
    }
  }
  /// Fisher-Yates shuffle with below(), so the permutation is the same everywhere.
  template <class T>
  void shuffle(T& items) {
    for (size_t i = items.size(); i > 1; --i) std::swap(items[i - 1], items[below(i)]);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace meshsmooth
