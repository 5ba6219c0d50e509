// Scratch space for the corners of one element that is not zero-filled on construction. Vec2's
// default member initializers make `Vec2 p[kMaxElementSize]` write 1 KiB for every element
// visited; in a validity or quality pass over a triangle mesh that zero-filling measured as most
// of the pass's time (docs/performance.md). Only the first n entries are ever written and read.
#pragma once
#include "core/mesh/geometry.h"
#include "core/mesh/mesh.h"

namespace meshsmooth {

struct CornerScratch {
  CornerScratch() {}  // leaves the union's array unconstructed: no per-element fill
  Vec2& operator[](int i) { return p[i]; }
  operator Vec2*() { return p; }
  union {
    Vec2 p[kMaxElementSize];
  };
};

}  // namespace meshsmooth
