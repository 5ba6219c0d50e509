// The editor's live geometric error of a surface: the two-sided Hausdorff distance between the
// surface as loaded and the current one, divided by the loaded mesh's mean edge length (the paper's
// Table 3 measure, as `meshsmooth compare` computes it, core/surface/surface_distance.h), measured
// after every cycle. GL-free; measure() is const and thread-safe, so the worker thread that runs
// the cycles measures them too and the UI never waits for it.
#pragma once
#include <memory>

#include "core/mesh/mesh.h"
#include "core/surface/bvh.h"

namespace meshsmooth::studio {

class GeometricErrorMeter {
 public:
  /// Sample spacing as a fraction of the loaded mean edge length. `meshsmooth compare` uses 0.05
  /// (about 400 samples per triangle); the live figure uses 0.25 (about 16 per triangle, 25 times
  /// fewer): its maximum is exact to within 0.25 edge lengths in the worst case (distance is
  /// 1-Lipschitz), and on smoothed surfaces it reads within a few percent of the dense figure
  /// (docs/editor.md has the measured comparison). The panel says it is the coarse figure.
  static constexpr double kLiveSpacingFraction = 0.25;

  /// Keeps a copy of `original` (a validated surface mesh with at least one element) and builds
  /// its BVH: O(T log T).
  explicit GeometricErrorMeter(const Mesh& original,
                               double spacing_fraction = kLiveSpacingFraction);

  /// Hausdorff(original, current) / mean edge length of the original. `current` has the
  /// original's topology. Cost: a BVH over `current` (O(T log T)) and samples * O(log T) queries.
  double measure(const Mesh& current) const;

  double spacing() const { return spacing_; }

 private:
  Mesh original_;
  TriangleBvh original_bvh_;
  double reference_length_ = 0, spacing_ = 0;
};

}  // namespace meshsmooth::studio
