#include "core/smoother/user_order.h"

#include <utility>

#include "core/mesh/error.h"

namespace meshsmooth {

namespace {

bool renumbers(const Mesh& mesh, ReorderMode mode) {
  if (mesh.dim != 2) return false;
  return mode == ReorderMode::On ||
         (mode == ReorderMode::Auto && mesh.num_elements() >= kReorderAutoElements);
}

/// `options` with every node id in the engine's numbering.
SmoothOptions engine_options(SmoothOptions options, const Reordering& order) {
  const std::vector<uint32_t> node_engine = renumbered_nodes(order);
  for (uint32_t& id : options.boundary.pins) id = node_engine[id];
  for (uint32_t& id : options.surface.feature_edges) id = node_engine[id];
  for (uint32_t& id : options.boundary.slide_edges) id = node_engine[id];
  return options;
}

}  // namespace

ReorderMode reorder_mode(const std::string& text, const std::string& what) {
  if (text == "auto") return ReorderMode::Auto;
  if (text == "on") return ReorderMode::On;
  if (text == "off") return ReorderMode::Off;
  throw MeshError(what + ": '" + text + "' is not one of auto | on | off");
}

UserOrderSmoother::UserOrderSmoother(Mesh mesh, const SmoothOptions& options, ReorderMode mode)
    : reordered_(renumbers(mesh, mode)),
      order_(reordered_ ? spatial_order(mesh) : Reordering{}),
      user_(reordered_ ? std::move(mesh) : Mesh{}),
      smoother_(reordered_ ? apply_order(user_, order_) : std::move(mesh),
                reordered_ ? engine_options(options, order_) : options) {}

const Mesh& UserOrderSmoother::user_mesh() {
  if (!reordered_) return smoother_.mesh();
  restore_positions(smoother_.mesh(), order_, user_);
  return user_;
}

Mesh UserOrderSmoother::take_user_mesh() {
  if (!reordered_) return smoother_.release_mesh();
  user_mesh();
  return std::move(user_);
}

std::vector<double> UserOrderSmoother::qualities() const {
  return reordered_ ? elements_to_user(smoother_.qualities(), order_) : smoother_.qualities();
}

std::vector<WorstElement> UserOrderSmoother::explain_worst(size_t k) {
  if (!reordered_) return smoother_.explain_worst(k);
  const std::vector<NodeFreedom> engine = smoother_.node_freedoms();
  std::vector<NodeFreedom> freedom(engine.size());
  for (size_t n = 0; n < engine.size(); ++n) freedom[order_.node_user[n]] = engine[n];
  return explain_worst_elements(user_mesh(), freedom, smoother_.options().metric, k);
}

}  // namespace meshsmooth
