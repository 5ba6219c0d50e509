// The tangential Laplacian as the cycle method of `--method laplace` on a surface mesh
// (core/surface/tangential_laplace.h): the baseline surface SSO is reported against. Its nodes
// are constrained by a SurfaceSso (feature lines, the surface as loaded) with the feature rules
// surface SSO uses, so both methods move the same nodes the same way. The geometric guard
// (SurfaceSsoOptions::max_deviation) is SurfaceSso's own, inside its cycle: not applied here. No
// finish pass (surface SSO's is an SSO pass) and no polish (it works in the plane).
#include "core/baselines/laplace.h"
#include "core/smoother/cycle_method.h"
#include "core/smoother/smoother.h"
#include "core/surface/sso_surface.h"
#include "core/surface/tangential_laplace.h"

namespace meshsmooth {

namespace {

class SurfaceLaplaceMethod final : public CycleMethod {
 public:
  explicit SurfaceLaplaceMethod(const Mesh& mesh)
      : constraints_(mesh, SurfaceSsoOptions{}), neighbours_(build_node_neighbours(mesh)) {}

  CycleReport step(SmootherState& s) override {
    const SmoothOptions& eff = s.options;
    constraints_.options().project = eff.surface.project;
    TangentialLaplaceOptions o;
    o.guard = eff.guard.enabled;
    o.guard_partial_rounds = eff.guard.partial_rounds;
    const TangentialLaplaceReport l =
        tangential_laplace_cycle(s.mesh, s.movable, neighbours_, constraints_, o, buffers_);
    CycleReport r;
    r.guarded = l.guarded;
    r.nodes_reset = l.nodes_reset;
    r.guard_rounds = l.guard_rounds;
    r.max_move = l.max_move;
    r.mean_move = l.mean_move;
    measure_positions(s.mesh, eff.metric, r, quality_);
    return r;
  }
  bool has_polish() const override { return false; }
  // The feature lines of surface SSO's default variant.
  void constraints_changed(const SmoothOptions& options, const Mesh& mesh,
                           std::vector<uint8_t>& movable) override {
    refresh_surface_constraints(options, mesh, true, constraints_, movable);
  }
  const SurfaceSso* surface() const override { return &constraints_; }
  void release_buffers() override {
    std::vector<double>().swap(quality_);
    buffers_ = TangentialLaplaceBuffers{};
  }

 private:
  SurfaceSso constraints_;     ///< the surface as loaded: BVH and feature lines
  NodeNeighbours neighbours_;  ///< edge neighbours, built once
  TangentialLaplaceBuffers buffers_;
  std::vector<double> quality_;
};

}  // namespace

std::unique_ptr<CycleMethod> make_surface_laplace(const Mesh& mesh) {
  return std::make_unique<SurfaceLaplaceMethod>(mesh);
}

}  // namespace meshsmooth
