// Where the views sit in the window: the window minus the sidebar, whole or split into original |
// now. Input, overlays and the frame all place themselves by it.
#pragma once
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "app/studio/document.h"

namespace meshsmooth::studio {

/// One view's rectangle in window coordinates (pixels, y down).
struct Region {
  double x = 0, y = 0, w = 1, h = 1;
  bool contains(ImVec2 p) const { return p.x >= x && p.x < x + w && p.y >= y && p.y < y + h; }
  Viewport viewport() const { return {w, h}; }
  Vec2 local(ImVec2 p) const { return {p.x - x, p.y - y}; }
};

/// The views drawn: [now], or [original, now] side by side; both use the one camera.
inline std::vector<Region> view_regions(const ViewState& view, float sidebar_width) {
  const ImGuiIO& io = ImGui::GetIO();
  Region r;
  r.x = view.show_panels ? sidebar_width : 0;
  r.w = std::max(1.0, double(io.DisplaySize.x) - r.x);
  r.h = std::max(1.0, double(io.DisplaySize.y));
  if (!view.split) return {r};
  Region left = r, right = r;
  left.w = std::floor(r.w / 2);
  right.x = r.x + left.w + 2;
  right.w = std::max(1.0, r.w - left.w - 2);
  return {left, right};
}

/// The view under `p` (an index into `views`), if any.
inline std::optional<size_t> view_at(const std::vector<Region>& views, ImVec2 p) {
  for (size_t i = 0; i < views.size(); ++i)
    if (views[i].contains(p)) return i;
  return std::nullopt;
}

}  // namespace meshsmooth::studio
