// A CycleBackend that runs on the CPU, for the tests of the Smoother's device plumbing without a
// GPU: its "device" is a second Smoother (device cpu, no history, no finish pass), so its cycles
// are the CPU Smoother's by construction, and it counts every call, so that a test can assert
// what was transferred and when.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/smoother/cycle_backend.h"
#include "core/smoother/smoother.h"

namespace meshsmooth::testing {

struct BackendCalls {
  int uploads = 0;           ///< upload(): the mesh and everything
  int position_uploads = 0;  ///< upload_positions()
  int movable_uploads = 0;   ///< set_movable()
  int param_uploads = 0;     ///< set_params()
  int cycles = 0;
  mutable int downloads = 0;  ///< download_positions()
  int checkpoints = 0, restores = 0;
};

class CpuCycleBackend final : public CycleBackend {
 public:
  /// `calls` outlives the backend (the Smoother owns the backend; the test reads the counts).
  explicit CpuCycleBackend(BackendCalls* calls) : calls_(calls) {}

  std::string name() const override { return "test CPU backend"; }
  std::string unsupported(const BackendCycleParams& p) const override {
    // The inner Smoother runs unguarded cycles as the paper variant (no node search, as the
    // device), which forces quality-gain weights and lambda by the same metric.
    if (!p.guard.enabled &&
        (p.cycle.weights != WeightMode::QualityGain || p.cycle.lambda_metric != p.cycle.metric))
      return "unguarded cycles need quality-gain weights here";
    if (p.cycle.metric == Metric::ScaledJacobian)
      return "scaled-jacobian not supported by the test backend";
    return "";
  }
  void upload(const Mesh& mesh, const std::vector<uint8_t>& movable,
              const BackendCycleParams& params) override {
    calls_->uploads++;
    Mesh m = mesh;
    m.pinned = pinned_from(movable);
    inner_ = std::make_unique<Smoother>(std::move(m), inner_options(params));
  }
  void upload_positions(const std::vector<Vec3>& points) override {
    calls_->position_uploads++;
    inner_->set_positions(points);
  }
  void set_movable(const std::vector<uint8_t>& movable) override {
    calls_->movable_uploads++;
    inner_->set_pinned_flags(pinned_from(movable));
  }
  void set_params(const BackendCycleParams& params) override {
    calls_->param_uploads++;
    inner_->options() = inner_options(params);
  }
  CycleReport cycle() override {
    calls_->cycles++;
    return inner_->step();
  }
  void download_positions(std::vector<Vec3>& points) const override {
    calls_->downloads++;
    const std::vector<Vec3>& p = inner_->mesh().points;
    for (size_t i = 0; i < points.size(); ++i) {
      points[i].x = p[i].x;
      points[i].y = p[i].y;
    }
  }
  void store_checkpoint() override {
    calls_->checkpoints++;
    checkpoint_ = inner_->mesh().points;
  }
  void restore_checkpoint() override {
    calls_->restores++;
    inner_->set_positions(checkpoint_);
  }
  double device_ms() const override { return 0.0; }

 private:
  // Movable = used, not pinned, not boundary (fixed boundary): pinning every node that is not
  // movable gives the inner Smoother the same flags.
  static std::vector<uint8_t> pinned_from(const std::vector<uint8_t>& movable) {
    std::vector<uint8_t> pinned(movable.size());
    for (size_t i = 0; i < movable.size(); ++i) pinned[i] = movable[i] ? 0 : 1;
    return pinned;
  }
  static SmoothOptions inner_options(const BackendCycleParams& p) {
    SmoothOptions o;
    o.sso.variant = p.guard.enabled ? SsoVariant::Default : SsoVariant::Paper;
    o.metric = p.cycle.metric;
    o.sso.lambda_metric = p.cycle.lambda_metric;
    o.sso.stretch = p.cycle.stretch;
    o.sso.weights = p.cycle.weights;
    o.sso.eta = p.cycle.eta;
    o.sso.gain_floor = p.cycle.gain_floor;
    o.guard = p.guard;
    o.keep_history = false;
    o.passes.finish = o.passes.polish = false;
    return o;
  }

  BackendCalls* calls_;
  std::unique_ptr<Smoother> inner_;
  std::vector<Vec3> checkpoint_;
};

}  // namespace meshsmooth::testing
