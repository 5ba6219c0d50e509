// The Laplacian baselines as a cycle method (core/baselines/laplace.h): the plain one moves every
// free node to its neighbours' mean, with no guard, and is reported as it ends, so that its
// inversions show; the smart one moves a node only when the minimum quality of its elements does
// not drop.
#include "core/baselines/laplace.h"
#include "core/smoother/cycle_method.h"
#include "core/smoother/smoother.h"

namespace meshsmooth {

namespace {

class LaplaceMethod final : public CycleMethod {
 public:
  LaplaceMethod(const Mesh& mesh, bool smart)
      : neighbours_(build_node_neighbours(mesh)), smart_(smart) {}
  CycleReport step(SmootherState& s) override {
    CycleReport r;
    LaplaceCycleReport l;
    if (smart_) {
      SmartLaplaceOptions so;
      so.metric = s.options.metric;
      l = smart_laplace_cycle(s.mesh, neighbours_, so);
      r.nodes_reset = l.nodes_rejected;
    } else {
      l = laplace_cycle(s.mesh, neighbours_);
    }
    r.max_move = l.max_move;
    r.mean_move = l.mean_move;
    measure_positions(s.mesh, s.options.metric, r, quality_);
    return r;
  }
  void release_buffers() override { std::vector<double>().swap(quality_); }

 private:
  NodeNeighbours neighbours_;  ///< edge neighbours, built once
  bool smart_;
  std::vector<double> quality_;
};

}  // namespace

std::unique_ptr<CycleMethod> make_laplace(const Mesh& mesh) {
  return std::make_unique<LaplaceMethod>(mesh, false);
}

std::unique_ptr<CycleMethod> make_smart_laplace(const Mesh& mesh) {
  return std::make_unique<LaplaceMethod>(mesh, true);
}

}  // namespace meshsmooth
