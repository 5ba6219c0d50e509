#include "app/studio/viewport_input.h"

// GL comes from render/gl.h (libepoxy) only; GLFW must not include a system GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "app/studio/picking.h"
#include "app/studio/shortcuts.h"

namespace meshsmooth::studio {

namespace {

Command make(CommandKind k, long n = 0) {
  Command c;
  c.kind = k;
  c.n = n;
  return c;
}

bool right_or_middle_drag() {
  return ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0) ||
         ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0);
}

// The split view's labels and the line between the two views.
void draw_split_labels(const Document& doc, const std::vector<Region>& vs, ImDrawList* dl) {
  char now[64];
  std::snprintf(now, sizeof now, "now (cycle %ld)", doc.cycle());
  dl->AddText(ImVec2(float(vs[0].x + 8), 8), IM_COL32(255, 255, 255, 220), "original");
  dl->AddText(ImVec2(float(vs[1].x + 8), 8), IM_COL32(255, 255, 255, 220), now);
  dl->AddLine(ImVec2(float(vs[1].x - 1), 0), ImVec2(float(vs[1].x - 1), float(vs[1].h)),
              IM_COL32(200, 200, 200, 255), 2);
}

void element_tooltip(const Document& doc, size_t e, const std::string& explanation) {
  ImGui::BeginTooltip();
  ImGui::Text("element %zu  (%d nodes)", e, doc.mesh().element_size(e));
  ImGui::Text("quality %.4f", doc.quality()[e]);
  ImGui::Text("last cycle %+.4f", doc.quality_change()[e]);
  if (!explanation.empty()) {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28);
    ImGui::TextUnformatted(explanation.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::EndTooltip();
}

void node_tooltip(const Mesh& mesh, size_t i) {
  ImGui::BeginTooltip();
  ImGui::Text("node %zu", i);
  ImGui::Text("%s%s", mesh.boundary[i] ? "boundary" : "interior", mesh.pinned[i] ? ", pinned" : "");
  ImGui::TextDisabled("click: %s", mesh.pinned[i] ? "unpin" : "pin");
  ImGui::EndTooltip();
}

}  // namespace

void handle_keys(UiState& ui, std::vector<Command>& out) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard) return;
  const int mods = (io.KeyCtrl ? GLFW_MOD_CONTROL : 0) | (io.KeyShift ? GLFW_MOD_SHIFT : 0) |
                   (io.KeyAlt ? GLFW_MOD_ALT : 0);
  for (const Shortcut& s : shortcuts())
    if (s.mods == mods && ImGui::IsKeyPressed(s.key)) out.push_back(s.command);
  for (ImWchar c : io.InputQueueCharacters)
    if (c == '?') ui.show_help = !ui.show_help;
}

void ViewportInput::clear_hover() {
  hover_node_.reset();
  hover_element_.reset();
}

void ViewportInput::explain_hover(Document& doc) {
  if (!hover_element_) return;
  const std::array<uint64_t, 6> key = doc.explanation_key(*hover_element_);
  if (hover_explained_ == key) return;
  const std::optional<WorstElement> w = doc.explain_element(*hover_element_);
  hover_explanation_ = w ? w->message : "";
  if (w)
    hover_explained_ = key;
  else
    hover_explained_.reset();  // a job runs: again once it has ended
}

void ViewportInput::handle(Document& doc, const std::vector<Region>& views, bool pick_waits,
                           std::vector<Command>& out) {
  ImGuiIO& io = ImGui::GetIO();
  const std::optional<size_t> view = view_at(views, left_down_ ? left_start_ : io.MousePos);
  const Region r = views[view ? *view : views.size() - 1];
  const bool over = view && !io.WantCaptureMouse;
  // Picking and selection act on the current mesh, so only in the "now" view.
  const bool pick = over && (!doc.view.split || *view == 1);
  if (doc.mesh().dim == 3)
    handle_3d(doc, r, over, pick, pick_waits, out);
  else
    handle_2d(doc, r, over, pick, out);
}

void ViewportInput::handle_2d(Document& doc, const Region& r, bool over, bool pick,
                              std::vector<Command>& out) {
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 mouse = io.MousePos;
  const Viewport vp = r.viewport();
  Camera2D& cam = doc.view.camera;
  if (over && io.MouseWheel != 0)
    cam.zoom_at(r.local(mouse), std::pow(1.15, double(io.MouseWheel)), vp);
  if (over && right_or_middle_drag()) cam.pan(io.MouseDelta.x, io.MouseDelta.y);

  const Vec2 world = cam.to_world(r.local(mouse), vp);
  const double pick_radius = 6.0 / cam.scale;
  const HoverKey key{world.x, world.y, pick_radius, doc.revisions().points,
                     doc.revisions().topology};
  if (!pick) {
    clear_hover();
    hover_key_.reset();
  } else if (!hover_key_ || !(*hover_key_ == key)) {
    hover_node_ = nearest_node(doc.mesh(), world, pick_radius);
    hover_element_.reset();
    if (!hover_node_) hover_element_ = element_at(doc.mesh(), world);
    hover_key_ = key;
  }
  explain_hover(doc);

  if (pick && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    left_down_ = true;
    left_start_ = mouse;
  }
  if (left_down_ && ImGui::IsMouseReleased(ImGuiMouseButton_Left))
    release(mouse, cam.to_world(r.local(left_start_), vp), world, true, out, true);
}

void ViewportInput::handle_3d(Document& doc, const Region& r, bool over, bool pick, bool pick_waits,
                              std::vector<Command>& out) {
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 mouse = io.MousePos;
  const Viewport vp = r.viewport();
  Camera3D& cam = doc.view.camera3d;
  if (over && io.MouseWheel != 0)
    cam.zoom_at(r.local(mouse), std::pow(1.15, double(io.MouseWheel)), vp);
  if (over && right_or_middle_drag()) cam.pan(io.MouseDelta.x, io.MouseDelta.y, vp);
  if (over && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    left_down_ = true;
    left_start_ = mouse;
    box_3d_ = io.KeyAlt;
  }
  const bool dragging = left_down_ && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 3);
  if (dragging && !box_3d_) {
    if (io.KeyShift)
      cam.pan(io.MouseDelta.x, io.MouseDelta.y, vp);
    else
      cam.orbit(io.MouseDelta.x, io.MouseDelta.y);
  }

  const Vec2 local = r.local(mouse);
  const HoverKey key{local.x,
                     local.y,
                     0,
                     doc.revisions().points,
                     doc.revisions().topology,
                     {cam.center.x, cam.center.y, cam.center.z, cam.distance, cam.yaw, cam.pitch,
                      vp.width, vp.height}};
  if (!pick || dragging || pick_waits) {
    clear_hover();
    hover_key_.reset();
  } else if (!hover_key_ || !(*hover_key_ == key)) {
    const Mesh& mesh = doc.mesh();
    const std::optional<RayHit> hit = ray_cast(mesh, cam.ray(local, vp));
    const double depth = hit ? hit->t : std::numeric_limits<double>::infinity();
    hover_node_ = nearest_node_3d(mesh, cam, vp, local, 6.0, depth, 0.05 * doc.mean_edge());
    hover_element_.reset();
    if (!hover_node_ && hit) hover_element_ = hit->element;
    hover_key_ = key;
  }
  explain_hover(doc);
  if (left_down_ && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    // Alt+drag: the visible nodes in the box, in the view's pixels.
    const bool box = box_3d_ && pick;
    release(mouse, r.local(left_start_), local, pick, out, box);
  }
}

// A click (the pointer moved under 3 px) pins or unpins the hovered node, else inspects the
// hovered element (none: closes the inspector); a drag selects the nodes in the box from
// `box_start` to `box_end` (Shift adds, Ctrl removes).
void ViewportInput::release(ImVec2 mouse, Vec2 box_start, Vec2 box_end, bool pick,
                            std::vector<Command>& out, bool box) {
  left_down_ = false;
  const bool click = std::hypot(mouse.x - left_start_.x, mouse.y - left_start_.y) < 3;
  if (click && pick) {
    out.push_back(hover_node_
                      ? make(CommandKind::TogglePin, long(*hover_node_))
                      : make(CommandKind::Inspect, hover_element_ ? long(*hover_element_) : -1));
  } else if (!click && box) {
    const ImGuiIO& io = ImGui::GetIO();
    Command c = make(CommandKind::SelectBox, io.KeyShift ? 1 : io.KeyCtrl ? 2 : 0);
    c.a = box_start.x;
    c.b = box_start.y;
    c.c = box_end.x;
    c.d = box_end.y;
    out.push_back(c);
  }
}

void ViewportInput::draw_overlays(const Document& doc, const std::vector<Region>& vs) const {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  if (vs.size() == 2 && doc.has_mesh()) draw_split_labels(doc, vs, dl);
  // Outlines, hover and the box belong to the current mesh: the "now" view.
  const Region r = vs.back();
  const Viewport vp = r.viewport();
  const bool three_d = doc.has_mesh() && doc.mesh().dim == 3;
  if (left_down_ && (!three_d || box_3d_)) {
    ImVec2 m = ImGui::GetIO().MousePos;
    dl->AddRect(left_start_, m, IM_COL32(0, 230, 255, 255), 0, 0, 1.5f);
    dl->AddRectFilled(left_start_, m, IM_COL32(0, 230, 255, 40));
  }
  if (!doc.has_mesh()) return;
  const Mesh& mesh = doc.mesh();
  auto screen = [&](Vec3 p) {
    if (three_d) {
      ScreenPoint s = doc.view.camera3d.to_screen(p, vp);
      return ImVec2(float(s.x + r.x), float(s.y + r.y));
    }
    Vec2 s = doc.view.camera.to_screen(xy(p), vp);
    return ImVec2(float(s.x + r.x), float(s.y + r.y));
  };
  auto outline = [&](size_t e, ImU32 colour, float width) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int k = 0; k < n; ++k)
      dl->AddLine(screen(mesh.points[v[k]]), screen(mesh.points[v[(k + 1) % n]]), colour, width);
  };
  if (doc.view.inspected && *doc.view.inspected < mesh.num_elements())
    outline(*doc.view.inspected, IM_COL32(255, 255, 255, 255), 2.5f);
  if (hover_element_) {
    outline(*hover_element_, IM_COL32(255, 255, 255, 200), 1.5f);
    element_tooltip(doc, *hover_element_,
                    hover_explained_ && (*hover_explained_)[0] == *hover_element_
                        ? hover_explanation_
                        : std::string());
  }
  if (hover_node_) {
    dl->AddCircle(screen(mesh.points[*hover_node_]), 7, IM_COL32(255, 255, 255, 255), 16, 2);
    node_tooltip(mesh, *hover_node_);
  }
}

}  // namespace meshsmooth::studio
