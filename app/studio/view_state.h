// How the document is shown: display settings, the cameras, and what the histogram and the
// inspector point at. Commands change it, the window reads it; it holds none of the user's work.
// GL-free.
#pragma once
#include <array>
#include <cstddef>
#include <optional>

#include "app/studio/camera.h"
#include "app/studio/camera3d.h"
#include "render/colormap.h"

namespace meshsmooth::studio {

/// Which nodes the viewport draws as points.
enum class NodeDisplay { None, Marked, All };  ///< Marked: pinned and selected nodes only

struct ViewState {
  render::ColorMapId colormap = render::ColorMapId::Viridis;
  bool reversed = false;
  render::ColorRange range;  ///< [0, 1] by default; the percentile range one click away
  bool show_edges = true;
  NodeDisplay nodes = NodeDisplay::Marked;
  bool show_panels = true;
  bool ghost = false;  ///< the original mesh's edges over the current one
  bool split = false;  ///< side by side: original | now, with one camera for both
  /// Surfaces: the feature lines the engine keeps nodes on, and their corners (fixed nodes).
  bool show_features = true;
  /// The full redraw of the mesh layers, in 4,096-primitive chunks per frame: 0 as many as fit
  /// the frame budget (measured, render/progressive_schedule.h), N > 0 exactly N, -1 all in
  /// one frame (not progressive).
  long progressive_chunks = 0;

  Camera2D camera;    ///< planar meshes
  Camera3D camera3d;  ///< surfaces (mesh().dim == 3)
  /// The 3D view's size in pixels (the window sets it every frame): box select on a surface
  /// takes its box in the view's pixels.
  Viewport viewport3d{1280, 800};
  /// Set by commands (and a load), fulfilled by the window before the next frame is drawn.
  bool fit_requested = false;

  /// The histogram's bins span the data (rounded out to its ticks) rather than [0, 1].
  bool histogram_fit_to_data = true;
  bool histogram_log = false;  ///< bar heights by log(1 + count): a few bad elements show
  /// Quality range picked in the histogram; its elements light up in the viewport.
  std::optional<std::array<double, 2>> highlight;
  /// The element shown in the SSO inspector.
  std::optional<size_t> inspected;
};

}  // namespace meshsmooth::studio
