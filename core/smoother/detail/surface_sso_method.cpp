// The surface SSO cycle method (SSO-QEM, core/surface/sso_surface.h) and its worst-element pass
// (core/surface/surface_finish.h), its polish (core/surface/surface_polish.h) and the tolerance
// pass that ends a run (core/surface/tolerance.h).
#include "core/smoother/cycle_method.h"
#include "core/smoother/smoother.h"
#include "core/surface/sso_surface.h"
#include "core/surface/surface_finish.h"
#include "core/surface/surface_polish.h"
#include "core/surface/tolerance.h"

namespace meshsmooth {

namespace {

class SurfaceSsoMethod final : public CycleMethod {
 public:
  explicit SurfaceSsoMethod(const Mesh& mesh) : sso_(mesh, SurfaceSsoOptions{}) {}

  CycleReport step(SmootherState& s) override {
    const SmoothOptions& eff = s.options;
    SurfaceSsoOptions& so = sso_.options();
    so.cycle = sso_cycle_params(eff);
    so.guard = eff.guard.enabled;
    so.guard_partial_rounds = eff.guard.partial_rounds;
    // The paper's Algorithm 2: eq. 8-10 as the only shape control (no projection, raw moves, no
    // geometric guard); the default adds what SurfaceSsoOptions documents.
    const bool paper = eff.sso.variant == SsoVariant::Paper;
    const SurfaceSsoOptions defaults;
    so.project = !paper && eff.surface.project;
    so.tangential = !paper && defaults.tangential;
    so.max_deviation = paper ? 0.0 : eff.surface.max_deviation;
    so.shrink = paper ? SurfaceSsoOptions::Shrink::Qem : defaults.shrink;
    const SurfaceCycleReport c = sso_.cycle(s.mesh);
    CycleReport r;
    r.guarded = c.guarded;
    r.nodes_reset = c.nodes_reset;
    r.guard_rounds = c.guard_rounds;
    r.max_move = c.max_move;
    r.mean_move = c.mean_move;
    measure_positions(s.mesh, eff.metric, r, quality_);
    return r;
  }

  // The surface worst-element pass: in each element's plane, projected, guarded.
  bool has_finish() const override { return true; }
  FinishReport finish(SmootherState& s) override {
    return surface_finish_worst_elements(s.mesh, sso_, s.options.metric, s.options.sso.stretch);
  }
  // The surface polish: a guarded tangential Laplacian (core/surface/surface_polish.h).
  PolishReport polish(SmootherState& s) override {
    return surface_polish_mean(s.mesh, sso_, s.options.metric);
  }
  // The tolerance as a bound on what compare measures (not in the paper's variant, which has
  // no geometric guard).
  ToleranceReport conclude(SmootherState& s) override {
    if (s.options.sso.variant == SsoVariant::Paper) return ToleranceReport{};
    ToleranceOptions o;
    o.max_deviation = s.options.surface.max_deviation;
    return enforce_tolerance_keeping_minimum(s.mesh, sso_, s.options.metric, s.options.sso.stretch,
                                             o);
  }
  bool keeps_best_state(const SmoothOptions& effective) const override {
    return effective.sso.variant == SsoVariant::Default;
  }
  std::string device_refusal(const SmoothOptions&) const override {
    return "surface meshes (SSO-QEM) run on the CPU";
  }
  void constraints_changed(const SmoothOptions& options, const Mesh& mesh,
                           std::vector<uint8_t>& movable) override {
    refresh_surface_constraints(options, mesh, options.sso.variant != SsoVariant::Paper, sso_,
                                movable);
  }
  const SurfaceSso* surface() const override { return &sso_; }
  void release_buffers() override { std::vector<double>().swap(quality_); }

 private:
  SurfaceSso sso_;  ///< the surface as loaded: quadrics, BVH, feature lines
  std::vector<double> quality_;
};

}  // namespace

void refresh_surface_constraints(const SmoothOptions& options, const Mesh& mesh, bool feature_lines,
                                 SurfaceSso& surface, std::vector<uint8_t>& movable) {
  FeatureOptions& f = surface.options().features;
  f.feature_angle_deg = feature_lines ? options.surface.feature_angle_deg : 180.0;
  f.corner_angle_deg = options.boundary.corner_angle_deg;
  f.min_quality = options.surface.feature_min_quality;
  f.min_chain_edges = options.surface.feature_min_chain;
  f.user_edges = options.surface.feature_edges;
  f.boundary_slides = options.boundary.mode == BoundaryMode::Slide;
  surface.refresh_constraints(mesh.pinned);
  movable = surface.movable();
}

std::unique_ptr<CycleMethod> make_surface_sso(const Mesh& mesh) {
  return std::make_unique<SurfaceSsoMethod>(mesh);
}

}  // namespace meshsmooth
