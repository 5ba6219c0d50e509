// The plain Laplacian baseline as a cycle method (core/baselines/laplace.h): free nodes only, no
// guard; reported as it ends, so that its inversions show.
#include "core/baselines/laplace.h"
#include "core/smoother/cycle_method.h"
#include "core/smoother/smoother.h"

namespace ms {

namespace {

class LaplaceMethod final : public CycleMethod {
 public:
  explicit LaplaceMethod(const Mesh& mesh) : neighbours_(build_node_neighbours(mesh)) {}
  CycleReport step(SmootherState& s) override {
    const LaplaceCycleReport l = laplace_cycle(s.mesh, neighbours_);
    CycleReport r;
    r.max_move = l.max_move;
    r.mean_move = l.mean_move;
    measure_positions(s.mesh, s.options.metric, r, quality_);
    return r;
  }
  void release_buffers() override { std::vector<double>().swap(quality_); }

 private:
  NodeNeighbours neighbours_;  ///< edge neighbours, built once
  std::vector<double> quality_;
};

}  // namespace

std::unique_ptr<CycleMethod> make_laplace(const Mesh& mesh) {
  return std::make_unique<LaplaceMethod>(mesh);
}

}  // namespace ms
