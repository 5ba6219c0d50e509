// Smoothing in the engine's numbering, results in the user's: a large planar mesh is smoothed
// renumbered along a space-filling curve (core/mesh/reorder.h), so a cycle's reads stay in cache
// whatever numbering the file or the caller's arrays have (a shuffled Table 4 size mesh took 2x as
// long per cycle as its curve order, measured); positions, per-element qualities and the worst
// elements come back in the user's numbering, the same bits. The one path `meshsmooth smooth` and
// the Python module's smooth() share.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/reorder.h"
#include "core/passes/explain.h"
#include "core/smoother/options.h"
#include "core/smoother/smoother.h"

namespace meshsmooth {

enum class ReorderMode { Auto, On, Off };

/// Planar meshes from this many elements are renumbered under ReorderMode::Auto.
constexpr size_t kReorderAutoElements = 100000;

/// "auto", "on" or "off"; anything else throws MeshError "`what`: 'TEXT' is not one of auto | on
/// | off".
ReorderMode reorder_mode(const std::string& text, const std::string& what);

class UserOrderSmoother {
 public:
  /// Takes `mesh` in the user's numbering (validated) and `options` whose node ids (pins, feature
  /// and slide edges) are the user's. Renumbers a planar mesh under `mode` (On, or Auto from
  /// kReorderAutoElements elements); never a surface, whose projection and guard keep trees of
  /// their own. Throws what the Smoother's constructor throws.
  UserOrderSmoother(Mesh mesh, const SmoothOptions& options, ReorderMode mode);

  /// The Smoother, in the engine's numbering: run it, step it, read its report and device status.
  Smoother& smoother() { return smoother_; }
  const Smoother& smoother() const { return smoother_; }
  bool reordered() const { return reordered_; }

  /// The mesh in the user's numbering at the Smoother's current positions (after a reorder, the
  /// positions copied back: O(nodes), exact).
  const Mesh& user_mesh();
  /// user_mesh(), given away without a copy; only destruction may follow.
  Mesh take_user_mesh();
  /// Each element's quality (the options' metric) in the user's element order.
  std::vector<double> qualities() const;
  /// The k worst elements explained (Smoother::explain_worst), with the user's element and node
  /// ids.
  std::vector<WorstElement> explain_worst(size_t k);

 private:
  bool reordered_;
  Reordering order_;  ///< engine -> user numbering, after a reorder
  Mesh user_;         ///< the mesh in the user's numbering, after a reorder (else empty)
  Smoother smoother_;
};

}  // namespace meshsmooth
