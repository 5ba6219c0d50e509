// What the keys and the pointer do over the views. The keys become Commands through the
// shortcut list; over a view, scroll zooms, drags pan or orbit (the cameras are view state: they
// move at once), and clicks and box drags become Commands (pin, inspect, select). It also draws
// what it tracks: the hover tooltips and outline, the drag box, the inspected element.
#pragma once
#include <imgui.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/commands.h"
#include "app/studio/ui_state.h"
#include "app/studio/view_layout.h"

namespace meshsmooth::studio {

/// The shortcuts pressed this frame (shortcuts.h), unless a text field has the keyboard; '?'
/// toggles the help.
void handle_keys(UiState& ui, std::vector<Command>& out);

class ViewportInput {
 public:
  /// This frame's pointer over `views`. `pick_waits`: the hover pick on a surface waits (the
  /// camera moves over a big mesh, and a ray cast over every triangle would hold the frame).
  void handle(Document& doc, const std::vector<Region>& views, bool pick_waits,
              std::vector<Command>& out);
  /// Nothing is hovered (no mesh, or a script run: wherever the pointer rests must not change
  /// the pictures).
  void clear_hover();
  /// The overlays of the "now" view and the split view's labels, over the mesh layers.
  void draw_overlays(const Document& doc, const std::vector<Region>& views) const;

 private:
  void handle_2d(Document& doc, const Region& r, bool over, bool pick, std::vector<Command>& out);
  /// Surfaces: orbit (drag), pan (Shift+drag, right/middle drag), zoom (scroll), click to pick,
  /// Alt+drag to box select.
  void handle_3d(Document& doc, const Region& r, bool over, bool pick, bool pick_waits,
                 std::vector<Command>& out);
  /// The left button came up at `mouse`: a click when `pick`, a box select from `box_start` to
  /// `box_end` when `box`.
  void release(ImVec2 mouse, Vec2 box_start, Vec2 box_end, bool pick, std::vector<Command>& out,
               bool box);
  /// The hovered element's explanation, redone only when the element or the document changed.
  void explain_hover(Document& doc);

  // Left-button drag in the viewport (box select) and hover state.
  bool left_down_ = false;
  bool box_3d_ = false;  ///< the left drag on a surface is a box select (Alt held at the press)
  ImVec2 left_start_;
  std::optional<size_t> hover_node_, hover_element_;
  // What the last pick saw: it is redone only when the cursor, the camera or the positions
  // change (a scan of the mesh: a few ms per million elements).
  struct HoverKey {
    double x, y, radius;
    uint64_t points, topology;
    std::array<double, 8> camera3d{};  ///< centre, distance, yaw, pitch, viewport (3D only)
    bool operator==(const HoverKey& o) const {
      return x == o.x && y == o.y && radius == o.radius && points == o.points &&
             topology == o.topology && camera3d == o.camera3d;
    }
  };
  std::optional<HoverKey> hover_key_;
  std::string hover_explanation_;  ///< what limits the hovered element ("" while a job runs)
  std::optional<std::array<uint64_t, 6>> hover_explained_;  ///< element and revisions of it
};

}  // namespace meshsmooth::studio
