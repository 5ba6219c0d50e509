// Methods side by side (issue 18): the whole default run of SSO, GETMe and the two Laplacians
// from the same start, each on its own engine, so the editor can show their histograms overlaid
// and their mean / min / invalid in one table, and keep the one the user picks. The runs are
// what `meshsmooth smooth --method X` runs on the same mesh and options. GL-free.
#pragma once
#include <atomic>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/quality/stats.h"
#include "core/smoother/smoother.h"

namespace meshsmooth::studio {

/// The methods compared, in the table's order.
constexpr SmoothMethod kComparedMethods[] = {SmoothMethod::Sso, SmoothMethod::Getme,
                                             SmoothMethod::SmartLaplace, SmoothMethod::Laplace};

/// One method's result.
struct MethodOutcome {
  SmoothMethod method = SmoothMethod::Sso;
  std::string error;  ///< why it did not run (a baseline on a surface); empty when it ran
  std::vector<Vec3> points;
  std::vector<double> quality;  ///< per element, under the comparison's metric
  QualityStats stats;           ///< of `quality`, as `meshsmooth stats` measures it
  std::vector<CycleReport> cycles;
  double seconds = 0;
};

/// Runs Smoother::run() of each method of kComparedMethods on `start` (its positions and pins)
/// under `options` with only the method changed, measuring the quality under `metric`. Checks
/// `cancel` before each method and each cycle (a method cut short is left out); `methods_done`
/// counts the methods finished. Cost: the four runs, one after the other.
std::vector<MethodOutcome> compare_methods(const Mesh& start, const SmoothOptions& options,
                                           Metric metric, const std::atomic<bool>& cancel,
                                           std::atomic<int>& methods_done);

}  // namespace meshsmooth::studio
