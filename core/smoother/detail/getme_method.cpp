// GETMe as a cycle method (core/baselines/getme.h): its simultaneous cycle with its own guard,
// and its sequential worst-first pass as the finish pass, as its authors run it.
#include "core/baselines/getme.h"
#include "core/smoother/cycle_method.h"
#include "core/smoother/smoother.h"

namespace meshsmooth {

namespace {

class GetmeMethod final : public CycleMethod {
 public:
  CycleReport step(SmootherState& s) override {
    const GetmeCycleReport g = getme_simultaneous_cycle(s.mesh, GetmeSimultaneousOptions{});
    CycleReport r;
    r.max_move = g.max_move;
    r.mean_move = g.mean_move;
    r.nodes_reset = g.nodes_reset;
    r.guard_rounds = g.guard_passes;
    r.guarded = true;
    measure_positions(s.mesh, s.options.metric, r, quality_);
    return r;
  }
  bool has_finish() const override { return true; }
  FinishReport finish(SmootherState& s) override {
    const GetmeResult g = getme_sequential(s.mesh, GetmeSequentialOptions{});
    FinishReport f;
    f.attempts = g.steps;
    f.accepted = g.steps_accepted;
    f.sso_moves = 0;
    f.mean_before = g.mean_before;
    f.min_before = g.min_before;
    f.mean_after = g.mean_after;
    f.min_after = g.min_after;
    f.seconds = g.seconds;
    f.stop_reason = "getme sequential pass (mean ratio)";
    return f;
  }
  // Its authors return the best state of the simultaneous stage.
  bool keeps_best_state(const SmoothOptions&) const override { return true; }
  void release_buffers() override { std::vector<double>().swap(quality_); }

 private:
  std::vector<double> quality_;
};

}  // namespace

std::unique_ptr<CycleMethod> make_getme() {
  return std::make_unique<GetmeMethod>();
}

}  // namespace meshsmooth
