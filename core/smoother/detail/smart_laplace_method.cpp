// The smart Laplacian baseline as a cycle method (core/baselines/laplace.h): a node moves to
// its neighbours' mean only when the minimum quality of its elements does not drop.
#include "core/baselines/laplace.h"
#include "core/smoother/cycle_method.h"
#include "core/smoother/smoother.h"

namespace ms {

namespace {

class SmartLaplaceMethod final : public CycleMethod {
 public:
  explicit SmartLaplaceMethod(const Mesh& mesh) : neighbours_(build_node_neighbours(mesh)) {}
  CycleReport step(SmootherState& s) override {
    SmartLaplaceOptions so;
    so.metric = s.options.metric;
    const LaplaceCycleReport l = smart_laplace_cycle(s.mesh, neighbours_, so);
    CycleReport r;
    r.max_move = l.max_move;
    r.mean_move = l.mean_move;
    r.nodes_reset = l.nodes_rejected;
    measure_positions(s.mesh, s.options.metric, r, quality_);
    return r;
  }
  void release_buffers() override { std::vector<double>().swap(quality_); }

 private:
  NodeNeighbours neighbours_;  ///< edge neighbours, built once
  std::vector<double> quality_;
};

}  // namespace

std::unique_ptr<CycleMethod> make_smart_laplace(const Mesh& mesh) {
  return std::make_unique<SmartLaplaceMethod>(mesh);
}

}  // namespace ms
