#include "core/smoother/cycle_method.h"

#include "core/mesh/error.h"
#include "core/quality/stats.h"
#include "core/smoother/smoother.h"

namespace meshsmooth {

FinishReport CycleMethod::finish(SmootherState&) {
  FinishReport f;
  f.skipped = true;
  f.stop_reason = "no finish pass for this method";
  return f;
}

ToleranceReport CycleMethod::conclude(SmootherState&) {
  return ToleranceReport{};
}

PolishReport CycleMethod::polish(SmootherState& state) {
  const SmoothOptions& o = state.options;
  return polish_mean(state.mesh, state.movable, any_slides(o.boundary) ? &state.slide : nullptr,
                     o.metric, o.sso.stretch, o.passes.polish_pass,
                     state.on_sweep ? *state.on_sweep : SweepCallback());
}

bool CycleMethod::keeps_best_state(const SmoothOptions&) const {
  return false;
}

std::string CycleMethod::device_refusal(const SmoothOptions&) const {
  return "only the sso method runs on the device";
}

std::unique_ptr<CycleMethod> make_cycle_method(SmoothMethod method, const Mesh& mesh) {
  if (mesh.dim != 2 && method != SmoothMethod::Sso && method != SmoothMethod::Laplace)
    throw MeshError(std::string("method ") + method_name(method) +
                    " smooths planar meshes only; this mesh is a surface in space (use sso or "
                    "laplace)");
  switch (method) {
    case SmoothMethod::Sso:
      return mesh.dim == 2 ? make_planar_sso(mesh) : make_surface_sso(mesh);
    case SmoothMethod::Getme:
      return make_getme();
    case SmoothMethod::SmartLaplace:
      return make_smart_laplace(mesh);
    case SmoothMethod::Laplace:
      return mesh.dim == 2 ? make_laplace(mesh) : make_surface_laplace(mesh);
  }
  throw MeshError("unknown smoothing method");
}

void measure_positions(const Mesh& mesh, Metric metric, CycleReport& r,
                       std::vector<double>& quality) {
  r.invalid = check_elements(mesh, metric, nullptr, &quality);  // one pass for both
  mean_and_min(quality, &r.mean_quality, &r.min_quality);
}

}  // namespace meshsmooth
