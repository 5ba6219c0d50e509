#include "app/studio/geometric_error.h"

#include <algorithm>
#include <future>

#include "core/surface/surface_distance.h"

namespace meshsmooth::studio {

GeometricErrorMeter::GeometricErrorMeter(const Mesh& original, double spacing_fraction)
    : original_(original),
      original_bvh_(TriangleBvh::from_mesh(original)),
      reference_length_(mean_edge_length(original)),
      spacing_(spacing_fraction * reference_length_) {}

double GeometricErrorMeter::measure(const Mesh& current) const {
  if (!(reference_length_ > 0) || original_bvh_.empty()) return 0.0;
  // The two directions are independent: one on a second thread halves the wall time (the
  // engine's threads are idle between cycles, when this runs).
  auto there = std::async(std::launch::async, [&] {
    const TriangleBvh current_bvh = TriangleBvh::from_mesh(current);
    return one_sided_distance(original_, current_bvh, spacing_).max;
  });
  const double back = one_sided_distance(current, original_bvh_, spacing_).max;
  return std::max(there.get(), back) / reference_length_;
}

}  // namespace meshsmooth::studio
