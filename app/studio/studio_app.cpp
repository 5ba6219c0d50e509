#include "app/studio/studio_app.h"

// GL comes from render/gl.h (libepoxy) only; GLFW must not include a system GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <limits>
#include <memory>

#include "app/studio/commands.h"
#include "app/studio/document.h"
#include "app/studio/picking.h"
#include "app/studio/settings.h"
#include "app/studio/shortcuts.h"
#include "app/studio/ui_state.h"
#include "core/quality/stats.h"
#include "render/frame_cache.h"
#include "render/gl.h"
#include "render/mesh_renderer.h"
#include "render/progressive_redraw.h"

namespace ms::studio {

namespace {

void glfw_error(int code, const char* what) {
  std::fprintf(stderr, "meshsmooth-studio: GLFW error %d: %s\n", code, what);
}

// Paths dropped onto the window, picked up by the frame loop as Open commands.
std::deque<std::string> g_dropped;
void on_drop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) g_dropped.push_back(paths[i]);
}

Command make(CommandKind k, std::string text = {}) {
  Command c;
  c.kind = k;
  c.text = std::move(text);
  return c;
}

// The viewport: the window minus the sidebar, in window coordinates (y down).
struct Region {
  double x = 0, y = 0, w = 1, h = 1;
  bool contains(ImVec2 p) const { return p.x >= x && p.x < x + w && p.y >= y && p.y < y + h; }
  Viewport viewport() const { return {w, h}; }
  Vec2 local(ImVec2 p) const { return {p.x - x, p.y - y}; }
};

class Studio {
 public:
  Studio(GLFWwindow* window, const StudioOptions& options, const Settings& settings)
      : window_(window), options_(options), renderer_(std::make_unique<render::MeshRenderer>()) {
    doc_.view.colormap = settings.colormap;
    doc_.view.reversed = settings.reversed;
    doc_.view.show_panels = settings.show_panels;
    doc_.view.show_edges = settings.show_edges;
    doc_.view.nodes = settings.nodes;
    ui_.recent_files = settings.recent_files;
  }
  /// The settings to keep for the next run.
  Settings settings() const;

  int run();

 private:
  Region region() const;
  /// The views drawn: [now], or [original, now] side by side; both use the one camera.
  std::vector<Region> views() const;
  /// The view under the mouse (index into views()), if any.
  std::optional<size_t> view_at(ImVec2 p) const;
  void handle_viewport_input(std::vector<Command>& out);
  /// Surfaces: orbit (drag), pan (Shift+drag, right/middle drag), zoom (scroll), click to pick.
  void handle_viewport_input_3d(std::vector<Command>& out, const Region& r, bool over, bool pick);
  bool is3d() const { return doc_.has_mesh() && doc_.mesh().dim == 3; }
  void handle_keys(std::vector<Command>& out);
  void draw_overlays();
  void draw_help();
  void sync_renderer();
  void draw_frame();
  bool run_script_step();
  /// Applies a command from the user (panels, keys, mouse, drops): asks first where it would
  /// drop unsaved work, and records opened files as recent.
  void request(const Command& c);
  void draw_confirmations();
  void draw_error_banner(const Region& r);
  int script_wait_ = 0;
  // How the last frame drew the mesh layers (for --timing): from the cache, the coarse stand-in,
  // the last chunks of a full picture (complete), or chunks of one still in progress.
  enum class FrameKind { Cached, Coarse, Full, Building };
  FrameKind last_kind_ = FrameKind::Full;
  // --timing: per-frame wall time (ms) of frames without a re-upload, by how they drew the mesh;
  // of frames with a re-upload; upload times; each full picture's time from its first chunk to
  // its completion, and its frames.
  std::vector<double> frame_ms_[4], upload_frame_ms_, upload_ms_, pass_ms_, pass_frames_;
  void print_timing() const;
  std::optional<Command> pending_open_;  ///< an Open waiting for "discard unsaved changes?"
  bool confirm_quit_ = false;
  bool asking() const { return pending_open_ || confirm_quit_ || ui_.confirm_overwrite; }
  // Confirmations opened and answered so far; a script's wait-answer holds until one more has
  // been answered than it had seen (so an answer that came before the line still counts).
  unsigned asked_ = 0, answered_ = 0, answers_seen_ = 0;
  bool script_interactive_ = false;  ///< script commands go through request()
  bool script_waiting_answer_ = false;
  size_t errors_seen_ = 0;

  GLFWwindow* window_;
  const StudioOptions& options_;
  std::unique_ptr<render::MeshRenderer> renderer_;
  std::unique_ptr<render::MeshRenderer> original_renderer_;  ///< the split view's "before"
  /// The last complete full drawing of the mesh layers, and the one being drawn over several
  /// frames (swapped when it is complete); the camera part of cache_'s key.
  std::unique_ptr<render::FrameCache> cache_ = std::make_unique<render::FrameCache>();
  std::unique_ptr<render::FrameCache> building_ = std::make_unique<render::FrameCache>();
  std::vector<double> cache_camera_key_;
  render::ProgressiveRedraw progressive_;
  double upload_ms_this_frame_ = 0;    ///< sync_renderer()'s time in the frame being drawn
  render::ProgressiveStep last_step_;  ///< the last frame's chunks of a full redraw
  render::FrameCache coarse_;  ///< a coarse frame, at kCoarseResolution of the window's size
  static constexpr double kCoarseResolution = 0.5;
  // The camera part of the last frame's drawing key, and when it last changed: the camera is
  // "moving" for kStillAfter after its last change, and a big mesh is then drawn coarse.
  std::vector<double> last_camera_key_;
  uint64_t camera_topology_ = 0;  ///< the mesh (topology revision) last_camera_key_ was taken on
  std::chrono::steady_clock::time_point camera_changed_{};
  bool camera_moving() const {
    return std::chrono::steady_clock::now() - camera_changed_ < kStillAfter;
  }
  static constexpr std::chrono::milliseconds kStillAfter{250};
  /// Above this many display triangles in view, camera frames draw the coarse stand-in.
  static constexpr size_t kCoarseAbove = 400000;
  uint64_t original_topology_ = ~uint64_t(0);
  Metric original_metric_ = Metric::Auto;
  Document doc_;
  UiState ui_;
  Document::Revisions seen_;
  bool synced_once_ = false;
  size_t script_next_ = 0;
  int frames_ = 0;
  int exit_code_ = 0;
  bool finished_ = false;
  // Left-button drag in the viewport (box select) and hover state.
  bool left_down_ = false;
  bool box_3d_ = false;  ///< the left drag on a surface is a box select (Alt held at the press)
  ImVec2 left_start_;
  std::optional<size_t> hover_node_, hover_element_;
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
};

Region Studio::region() const {
  ImGuiIO& io = ImGui::GetIO();
  Region r;
  r.x = doc_.view.show_panels ? ui_.sidebar_width : 0;
  r.w = std::max(1.0, double(io.DisplaySize.x) - r.x);
  r.h = std::max(1.0, double(io.DisplaySize.y));
  return r;
}

Settings Studio::settings() const {
  Settings s;
  s.colormap = doc_.view.colormap;
  s.reversed = doc_.view.reversed;
  s.show_panels = doc_.view.show_panels;
  s.show_edges = doc_.view.show_edges;
  s.nodes = doc_.view.nodes;
  glfwGetWindowSize(window_, &s.width, &s.height);
  s.recent_files = ui_.recent_files;
  return s;
}

void Studio::request(const Command& c) {
  const bool may_ask =
      c.kind == CommandKind::Open || c.kind == CommandKind::Quit || c.kind == CommandKind::Export;
  if (may_ask && asking()) return;  // one question at a time
  if (c.kind == CommandKind::Open && doc_.has_mesh() && doc_.dirty()) {
    pending_open_ = c;
    ++asked_;
    return;
  }
  if (c.kind == CommandKind::Quit && doc_.has_mesh() && doc_.dirty()) {
    confirm_quit_ = true;
    ++asked_;
    return;
  }
  std::error_code ec;
  if (c.kind == CommandKind::Export && std::filesystem::exists(c.text, ec)) {
    ui_.confirm_overwrite = c.text;
    ++asked_;
    return;
  }
  apply(doc_, c);
}

// Both dialogs are modal and answer to keys as well as clicks (Esc cancels; O overwrites, D
// discards), unless a text field has the keyboard.
void Studio::draw_confirmations() {
  ImGuiIO& io = ImGui::GetIO();
  auto key = [&](int k) { return !io.WantTextInput && ImGui::IsKeyPressed(k, false); };
  const ImVec2 centre(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f);
  if (ui_.confirm_overwrite) {
    ImGui::OpenPopup("Overwrite?");
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal("Overwrite?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::Text("%s exists.", ui_.confirm_overwrite->c_str());
      ImGui::TextUnformatted("Overwrite it?");
      const bool overwrite = ImGui::Button("Overwrite (O)") || key(GLFW_KEY_O);
      ImGui::SameLine();
      const bool cancel = ImGui::Button("Cancel (Esc)") || key(GLFW_KEY_ESCAPE);
      if (overwrite) apply(doc_, make(CommandKind::Export, *ui_.confirm_overwrite));
      if (overwrite || cancel) {
        ui_.confirm_overwrite.reset();
        ++answered_;
        ImGui::CloseCurrentPopup();
      }
      ImGui::EndPopup();
    }
    return;
  }
  if (pending_open_ || confirm_quit_) ImGui::OpenPopup("Unsaved changes");
  ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize))
    return;
  ImGui::Text("%s has changes that are not exported (cycle %ld).", doc_.path().c_str(),
              doc_.cycle());
  ImGui::TextUnformatted(pending_open_ ? "Open another mesh and drop them?"
                                       : "Quit and drop them?");
  ImGui::SetNextItemWidth(360);
  ImGui::InputText("export to", ui_.export_path, sizeof ui_.export_path);
  auto close = [&] {
    pending_open_.reset();
    confirm_quit_ = false;
    ++answered_;
    ImGui::CloseCurrentPopup();
  };
  if (ImGui::Button("Export, then continue") && ui_.export_path[0]) {
    Command e = make(CommandKind::Export, ui_.export_path);
    if (apply(doc_, e).ok) {
      const std::optional<Command> open = pending_open_;
      if (confirm_quit_) doc_.quit_requested = true;
      close();
      if (open) apply(doc_, *open);
    }
  }
  ImGui::SameLine();
  if (ImGui::Button(pending_open_ ? "Discard and open (D)" : "Discard and quit (D)") ||
      key(GLFW_KEY_D)) {
    if (pending_open_) apply(doc_, *pending_open_);
    if (confirm_quit_) doc_.quit_requested = true;
    close();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel (Esc)") || key(GLFW_KEY_ESCAPE)) close();
  ImGui::EndPopup();
}

// The latest error stays visible over the viewport until the next one or a click on it.
void Studio::draw_error_banner(const Region& r) {
  const auto& log = doc_.log_lines();
  size_t errors = 0;
  const LogLine* last = nullptr;
  for (const LogLine& l : log)
    if (l.level == LogLine::Level::Error) {
      ++errors;
      last = &l;
    }
  if (!last || errors == errors_seen_) return;
  ImGui::SetNextWindowPos(ImVec2(float(r.x + 10), 10));
  ImGui::SetNextWindowBgAlpha(0.9f);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.45f, 0.08f, 0.08f, 1));
  ImGui::Begin("##error", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  ImGui::PushTextWrapPos(float(r.w - 40));
  ImGui::TextUnformatted(last->text.c_str());
  ImGui::PopTextWrapPos();
  if (ImGui::SmallButton("dismiss")) errors_seen_ = errors;
  ImGui::End();
  ImGui::PopStyleColor();
}

std::vector<Region> Studio::views() const {
  Region r = region();
  if (!doc_.view.split) return {r};
  Region left = r, right = r;
  left.w = std::floor(r.w / 2);
  right.x = r.x + left.w + 2;
  right.w = std::max(1.0, r.w - left.w - 2);
  return {left, right};
}

std::optional<size_t> Studio::view_at(ImVec2 p) const {
  std::vector<Region> v = views();
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i].contains(p)) return i;
  return std::nullopt;
}

void Studio::handle_keys(std::vector<Command>& out) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard) return;
  const int mods = (io.KeyCtrl ? GLFW_MOD_CONTROL : 0) | (io.KeyShift ? GLFW_MOD_SHIFT : 0) |
                   (io.KeyAlt ? GLFW_MOD_ALT : 0);
  for (const Shortcut& s : shortcuts())
    if (s.mods == mods && ImGui::IsKeyPressed(s.key)) out.push_back(s.command);
  for (ImWchar c : io.InputQueueCharacters)
    if (c == '?') ui_.show_help = !ui_.show_help;
}

void Studio::handle_viewport_input(std::vector<Command>& out) {
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 mouse = io.MousePos;
  const std::optional<size_t> view = view_at(left_down_ ? left_start_ : mouse);
  const Region r = views()[view ? *view : views().size() - 1];
  const Viewport vp = r.viewport();
  const bool over = view && !io.WantCaptureMouse;
  // Picking and selection act on the current mesh, so only in the "now" view.
  const bool pick = over && (!doc_.view.split || *view == 1);
  // A script run ignores the mouse: wherever the pointer rests must not change the pictures.
  if (!doc_.has_mesh() || !options_.script_path.empty()) {
    hover_node_.reset();
    hover_element_.reset();
    return;
  }
  if (is3d()) {
    handle_viewport_input_3d(out, r, over, pick);
    return;
  }

  if (over && io.MouseWheel != 0)
    doc_.view.camera.zoom_at(r.local(mouse), std::pow(1.15, double(io.MouseWheel)), vp);
  if (over && (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0) ||
               ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0)))
    doc_.view.camera.pan(io.MouseDelta.x, io.MouseDelta.y);

  const Vec2 world = doc_.view.camera.to_world(r.local(mouse), vp);
  const double pick_radius = 6.0 / doc_.view.camera.scale;
  // The pick is a scan of the mesh (a few ms per million elements): redone only when the cursor,
  // the view or the positions changed.
  const HoverKey key{world.x, world.y, pick_radius, doc_.revisions().points,
                     doc_.revisions().topology};
  if (!pick) {
    hover_node_.reset();
    hover_element_.reset();
    hover_key_.reset();
  } else if (!hover_key_ || !(*hover_key_ == key)) {
    hover_node_ = nearest_node(doc_.mesh(), world, pick_radius);
    hover_element_.reset();
    if (!hover_node_) hover_element_ = element_at(doc_.mesh(), world);
    hover_key_ = key;
  }

  if (pick && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    left_down_ = true;
    left_start_ = mouse;
  }
  if (left_down_ && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    left_down_ = false;
    const double moved = std::hypot(mouse.x - left_start_.x, mouse.y - left_start_.y);
    if (moved < 3) {
      if (hover_node_) {
        Command c = make(CommandKind::TogglePin);
        c.n = long(*hover_node_);
        out.push_back(c);
      } else {
        Command c = make(CommandKind::Inspect);
        c.n = hover_element_ ? long(*hover_element_) : -1;
        out.push_back(c);
      }
    } else {
      Vec2 a = doc_.view.camera.to_world(r.local(left_start_), vp);
      Command c = make(CommandKind::SelectBox);
      c.a = a.x;
      c.b = a.y;
      c.c = world.x;
      c.d = world.y;
      c.n = io.KeyShift ? 1 : io.KeyCtrl ? 2 : 0;
      out.push_back(c);
    }
  }
}

void Studio::handle_viewport_input_3d(std::vector<Command>& out, const Region& r, bool over,
                                      bool pick) {
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 mouse = io.MousePos;
  const Viewport vp = r.viewport();
  Camera3D& cam = doc_.view.camera3d;
  if (over && io.MouseWheel != 0)
    cam.zoom_at(r.local(mouse), std::pow(1.15, double(io.MouseWheel)), vp);
  if (over && (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0) ||
               ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0)))
    cam.pan(io.MouseDelta.x, io.MouseDelta.y, vp);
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
                     doc_.revisions().points,
                     doc_.revisions().topology,
                     {cam.center.x, cam.center.y, cam.center.z, cam.distance, cam.yaw, cam.pitch,
                      vp.width, vp.height}};
  // While the camera moves over a big mesh the pick (a scan of every triangle) waits.
  const bool big = renderer_->num_triangles() > kCoarseAbove;
  if (!pick || dragging || (big && camera_moving())) {
    hover_node_.reset();
    hover_element_.reset();
    hover_key_.reset();
  } else if (!hover_key_ || !(*hover_key_ == key)) {
    const Mesh& mesh = doc_.mesh();
    const std::optional<RayHit> hit = ray_cast(mesh, cam.ray(local, vp));
    const double depth = hit ? hit->t : std::numeric_limits<double>::infinity();
    hover_node_ = nearest_node_3d(mesh, cam, vp, local, 6.0, depth, 0.05 * doc_.mean_edge());
    hover_element_.reset();
    if (!hover_node_ && hit) hover_element_ = hit->element;
    hover_key_ = key;
  }
  if (left_down_ && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    left_down_ = false;
    const double moved = std::hypot(mouse.x - left_start_.x, mouse.y - left_start_.y);
    if (moved < 3 && pick) {
      Command c = make(hover_node_ ? CommandKind::TogglePin : CommandKind::Inspect);
      c.n = hover_node_ ? long(*hover_node_) : hover_element_ ? long(*hover_element_) : -1;
      out.push_back(c);
    } else if (box_3d_ && pick) {
      // Alt+drag: the visible nodes in the box, in the view's pixels (Shift adds, Ctrl removes).
      const Vec2 a = r.local(left_start_);
      Command c = make(CommandKind::SelectBox);
      c.a = a.x;
      c.b = a.y;
      c.c = local.x;
      c.d = local.y;
      c.n = io.KeyShift ? 1 : io.KeyCtrl ? 2 : 0;
      out.push_back(c);
    }
  }
}

void Studio::draw_overlays() {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const std::vector<Region> vs = views();
  if (vs.size() == 2 && doc_.has_mesh()) {
    char now[64];
    std::snprintf(now, sizeof now, "now (cycle %ld)", doc_.cycle());
    dl->AddText(ImVec2(float(vs[0].x + 8), 8), IM_COL32(255, 255, 255, 220), "original");
    dl->AddText(ImVec2(float(vs[1].x + 8), 8), IM_COL32(255, 255, 255, 220), now);
    dl->AddLine(ImVec2(float(vs[1].x - 1), 0), ImVec2(float(vs[1].x - 1), float(vs[1].h)),
                IM_COL32(200, 200, 200, 255), 2);
  }
  // Outlines, hover and the box belong to the current mesh: the "now" view.
  const Region r = vs.back();
  const Viewport vp = r.viewport();
  const bool three_d = is3d();
  auto screen = [&](Vec3 p) {
    if (three_d) {
      ScreenPoint s = doc_.view.camera3d.to_screen(p, vp);
      return ImVec2(float(s.x + r.x), float(s.y + r.y));
    }
    Vec2 s = doc_.view.camera.to_screen(xy(p), vp);
    return ImVec2(float(s.x + r.x), float(s.y + r.y));
  };
  if (left_down_ && (!three_d || box_3d_)) {
    ImVec2 m = ImGui::GetIO().MousePos;
    dl->AddRect(left_start_, m, IM_COL32(0, 230, 255, 255), 0, 0, 1.5f);
    dl->AddRectFilled(left_start_, m, IM_COL32(0, 230, 255, 40));
  }
  if (!doc_.has_mesh()) return;
  const Mesh& mesh = doc_.mesh();
  auto outline = [&](size_t e, ImU32 colour, float width) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int k = 0; k < n; ++k)
      dl->AddLine(screen(mesh.points[v[k]]), screen(mesh.points[v[(k + 1) % n]]), colour, width);
  };
  if (doc_.view.inspected && *doc_.view.inspected < mesh.num_elements())
    outline(*doc_.view.inspected, IM_COL32(255, 255, 255, 255), 2.5f);
  if (hover_element_) {
    outline(*hover_element_, IM_COL32(255, 255, 255, 200), 1.5f);
    const size_t e = *hover_element_;
    ImGui::BeginTooltip();
    ImGui::Text("element %zu  (%d nodes)", e, mesh.element_size(e));
    ImGui::Text("quality %.4f", doc_.quality()[e]);
    ImGui::Text("last cycle %+.4f", doc_.quality_change()[e]);
    ImGui::EndTooltip();
  }
  if (hover_node_) {
    const size_t i = *hover_node_;
    dl->AddCircle(screen(mesh.points[i]), 7, IM_COL32(255, 255, 255, 255), 16, 2);
    ImGui::BeginTooltip();
    ImGui::Text("node %zu", i);
    ImGui::Text("%s%s", mesh.boundary[i] ? "boundary" : "interior",
                mesh.pinned[i] ? ", pinned" : "");
    ImGui::TextDisabled("click: %s", mesh.pinned[i] ? "unpin" : "pin");
    ImGui::EndTooltip();
  }
}

void Studio::draw_help() {
  if (!ui_.show_help) return;
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                          ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::Begin("Shortcuts (? closes)", &ui_.show_help, ImGuiWindowFlags_AlwaysAutoResize);
  if (ImGui::BeginTable("keys", 2)) {
    auto row = [](const char* k, const char* w) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(k);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(w);
    };
    for (const Shortcut& s : shortcuts()) row(s.keys, s.what);
    row("?", "this help");
    row("scroll", "zoom about the cursor");
    row("right/middle drag", "pan");
    row("drag (surface)", "orbit about the centre; Shift+drag pans");
    row("click node", "pin / unpin it");
    row("click element", "inspect it");
    row("drag (planar)", "box select (Shift adds, Ctrl removes)");
    row("Alt+drag (surface)", "box select the visible nodes (Shift adds, Ctrl removes)");
    ImGui::EndTable();
  }
  ImGui::End();
}

void Studio::sync_renderer() {
  if (!doc_.has_mesh()) return;
  const Document::Revisions& rev = doc_.revisions();
  const Mesh& mesh = doc_.mesh();
  const bool all = !synced_once_ || rev.topology != seen_.topology;
  if (all) {
    renderer_->set_mesh(mesh);
    renderer_->set_ghost_points(doc_.original_points());
  } else if (rev.points != seen_.points) {
    renderer_->update_points(mesh);
  }
  if (all || rev.quality != seen_.quality) renderer_->update_quality(doc_.quality());
  if (all || rev.flags != seen_.flags) renderer_->update_node_flags(doc_.node_flags());
  seen_ = rev;
  synced_once_ = true;
  if (doc_.view.split && (original_topology_ != rev.topology || original_metric_ != doc_.metric() ||
                          !original_renderer_)) {
    if (!original_renderer_) original_renderer_ = std::make_unique<render::MeshRenderer>();
    Mesh before = mesh;
    before.points = doc_.original_points();
    original_renderer_->set_mesh(before);
    original_renderer_->update_quality(element_qualities(before, doc_.metric()));
    original_renderer_->update_node_flags(doc_.node_flags());
    original_topology_ = rev.topology;
    original_metric_ = doc_.metric();
  }
}

void Studio::draw_frame() {
  int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
  glfwGetFramebufferSize(window_, &fb_w, &fb_h);
  glfwGetWindowSize(window_, &win_w, &win_h);
  const double sx = win_w > 0 ? double(fb_w) / win_w : 1.0;
  const double sy = win_h > 0 ? double(fb_h) / win_h : 1.0;
  glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
  struct ViewDraw {
    render::ViewTransform v;
    render::DrawStyle style;
    bool before;
  };
  std::vector<ViewDraw> draws;
  // Everything the mesh layers' pixels depend on: the camera part, then style and data.
  std::vector<double> camera_key, key;
  if (doc_.has_mesh()) {
    const std::vector<Region> vs = views();
    for (size_t i = 0; i < vs.size(); ++i) {
      const Region& r = vs[i];
      render::ViewTransform v;
      v.x = int(std::lround(r.x * sx));
      v.width = std::max(1, int(std::lround(r.w * sx)));
      v.height = std::max(1, int(std::lround(r.h * sy)));
      v.y = fb_h - v.height - int(std::lround(r.y * sy));
      v.center_x = doc_.view.camera.center.x;
      v.center_y = doc_.view.camera.center.y;
      v.scale = doc_.view.camera.scale * sx;
      double pixels_per_unit = doc_.view.camera.scale;
      if (is3d()) {
        v.perspective = true;
        v.view_matrix = doc_.view.camera3d.view_matrix();
        v.projection_matrix = doc_.view.camera3d.projection_matrix(r.viewport());
        pixels_per_unit = doc_.view.camera3d.pixels_per_unit(r.viewport());
      }
      render::DrawStyle style;
      style.colormap = doc_.view.colormap;
      style.reversed = doc_.view.reversed;
      style.range = doc_.color_range();
      // Edges closer than ~3 px would only darken the fill (and cost the most to draw).
      style.edges = doc_.view.show_edges && doc_.mean_edge() * pixels_per_unit >= 3.0;
      style.nodes = int(doc_.view.nodes);
      style.ghost = doc_.view.ghost;
      if (doc_.view.highlight) {
        style.highlight = true;
        style.highlight_range = *doc_.view.highlight;
      }
      const bool before = vs.size() == 2 && i == 0;
      if (before) style.ghost = false;
      draws.push_back({v, style, before});
      camera_key.insert(camera_key.end(), {double(v.x), double(v.y), double(v.width),
                                           double(v.height), v.center_x, v.center_y, v.scale});
      if (v.perspective) {
        camera_key.insert(camera_key.end(), v.view_matrix.begin(), v.view_matrix.end());
        camera_key.insert(camera_key.end(), v.projection_matrix.begin(), v.projection_matrix.end());
      }
      key.insert(key.end(), {double(style.colormap), double(style.reversed), style.range[0],
                             style.range[1], double(style.edges), double(style.nodes),
                             double(style.ghost), double(style.highlight), style.highlight_range[0],
                             style.highlight_range[1], double(before)});
    }
    const Document::Revisions& rev = doc_.revisions();
    key.insert(key.end(),
               {double(rev.points), double(rev.quality), double(rev.flags), double(rev.topology),
                double(original_topology_), double(int(original_metric_))});
  }
  key.insert(key.begin(), camera_key.begin(), camera_key.end());
  const auto now = std::chrono::steady_clock::now();
  const uint64_t topology = doc_.has_mesh() ? doc_.revisions().topology : 0;
  if (camera_key != last_camera_key_) {
    // The first drawing of a mesh (and its fit) is no camera motion.
    if (!last_camera_key_.empty() && topology == camera_topology_) camera_changed_ = now;
    last_camera_key_ = camera_key;
  }
  camera_topology_ = topology;
  const int coarse_w = std::max(1, int(fb_w * kCoarseResolution));
  const int coarse_h = std::max(1, int(fb_h * kCoarseResolution));
  // The coarse stand-in for this drawing key, drawn at most once per key.
  auto show_coarse = [&] {
    if (!coarse_.holds(key, coarse_w, coarse_h)) {
      coarse_.begin(key, coarse_w, coarse_h);
      glViewport(0, 0, coarse_w, coarse_h);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      for (const ViewDraw& d : draws)
        (d.before ? *original_renderer_ : *renderer_)
            .draw_coarse(render::scaled(d.v, kCoarseResolution), d.style);
      coarse_.end();
    }
    coarse_.blit_scaled(fb_w, fb_h);
  };
  if (cache_->holds(key, fb_w, fb_h)) {
    progressive_.cancel();  // a pass for another key (the view went back to the cached one)
    cache_->blit();
    last_kind_ = FrameKind::Cached;
  } else {
    size_t in_view = 0;
    for (const ViewDraw& d : draws)
      in_view += (d.before ? *original_renderer_ : *renderer_).visible_triangles(d.v);
    // Coarse while the camera moves, and while Play runs (a new picture after every cycle: the
    // full one would hold the window for a second each time on a big mesh). A script never
    // draws coarse, nor a frame that is screenshot: they show the mesh as it is.
    if (options_.script_path.empty() && in_view > kCoarseAbove &&
        (camera_moving() || doc_.playing) && !doc_.pending_screenshot) {
      show_coarse();
      progressive_.cancel();
      last_kind_ = FrameKind::Coarse;
    } else {
      // The full picture, a budget of chunks a frame; all at once while the camera moves or
      // Play runs over a mesh small enough to go without the stand-in (a pass would restart on
      // every change and the picture would wait for the changes to stop).
      const long setting = doc_.view.progressive_chunks;
      const bool changing = options_.script_path.empty() && (camera_moving() || doc_.playing);
      const size_t max_chunks =
          setting < 0 || changing ? render::ProgressiveRedraw::kAll : size_t(setting);
      std::vector<render::ViewDraw> views_drawn;
      for (const ViewDraw& d : draws)
        views_drawn.push_back(
            {d.before ? original_renderer_.get() : renderer_.get(), d.v, d.style});
      last_step_ = progressive_.advance(*building_, key, fb_w, fb_h, views_drawn, max_chunks,
                                        upload_ms_this_frame_);
      if (last_step_.complete) {
        std::swap(cache_, building_);
        cache_camera_key_ = camera_key;
        cache_->blit();
        last_kind_ = FrameKind::Full;
        if (options_.timing) {
          pass_ms_.push_back(progressive_.pass_ms());
          pass_frames_.push_back(double(progressive_.pass_frames()));
        }
      } else {
        // Until it is complete: the previous picture where only the data changed (same
        // camera), else the stand-in if it is built (drawing it costs ~30 ms; building it 0.15-0.3
        // s, too long for one frame), else the chunks drawn so far.
        bool coarse_ready = true;
        for (const render::ViewDraw& d : views_drawn) coarse_ready &= d.renderer->coarse_ready();
        if (cache_->holds_size(fb_w, fb_h) && cache_camera_key_ == camera_key)
          cache_->blit();
        else if (coarse_.holds(key, coarse_w, coarse_h) || coarse_ready)
          show_coarse();
        else
          building_->blit();
        last_kind_ = FrameKind::Building;
      }
    }
  }
  glViewport(0, 0, fb_w, fb_h);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  // A screenshot shows the complete picture: it waits for the last chunks of a full redraw (the
  // script holds its next line meanwhile).
  if (doc_.pending_screenshot && last_kind_ != FrameKind::Building) {
    std::string error;
    if (render::save_framebuffer_png(fb_w, fb_h, *doc_.pending_screenshot, &error)) {
      doc_.log(LogLine::Level::Info, "screenshot " + *doc_.pending_screenshot);
    } else {
      doc_.log(LogLine::Level::Error, error);
      if (!options_.script.empty()) {
        std::fprintf(stderr, "meshsmooth-studio: %s\n", error.c_str());
        exit_code_ = 2;
        finished_ = true;
      }
    }
    doc_.pending_screenshot.reset();
  }
}

// Applies the next script command; returns false when the script is done or failed.
bool Studio::run_script_step() {
  if (doc_.pending_screenshot) return true;  // until the frame with the complete picture
  if (script_next_ >= options_.script.size() && script_wait_ == 0 && !script_waiting_answer_)
    return false;
  if (script_wait_ > 0) {
    --script_wait_;
    return true;
  }
  if (script_waiting_answer_) {
    if (answered_ <= answers_seen_ || asking()) return true;
    answers_seen_ = answered_;
    script_waiting_answer_ = false;
  }
  if (script_next_ >= options_.script.size()) return false;
  const ScriptLine& line = options_.script[script_next_++];
  switch (line.directive) {
    case ScriptDirective::Frames:
      script_wait_ = line.wait_frames - 1;
      return true;
    case ScriptDirective::Interactive:
      script_interactive_ = line.on;
      return true;
    case ScriptDirective::WaitAnswer:
      script_waiting_answer_ = true;
      return true;
    case ScriptDirective::Drop: {
      // The same function GLFW calls when files are dropped onto the window.
      const char* paths[] = {line.path.c_str()};
      on_drop(window_, 1, paths);
      return true;
    }
    case ScriptDirective::Command:
      break;
  }
  if (script_interactive_) {
    // As if the user had asked: confirmations may open; failures go to the log and the banner.
    request(line.command);
    return true;
  }
  CommandResult res = apply(doc_, line.command);
  if (!res.ok) {
    std::fprintf(stderr, "meshsmooth-studio: %s:%d: %s\n", options_.script_path.c_str(), line.line,
                 res.message.c_str());
    exit_code_ = 2;
    return false;
  }
  if (!res.message.empty()) std::fprintf(stderr, "meshsmooth-studio: %s\n", res.message.c_str());
  return true;
}

int Studio::run() {
  const bool scripted = !options_.script_path.empty();
  // Interactive: reading, and cycles, run off the UI thread; a script works synchronously.
  doc_.background_jobs = !scripted;
  if (!options_.mesh_path.empty()) {
    CommandResult res = apply(doc_, make(CommandKind::Open, options_.mesh_path));
    if (!res.ok) {
      std::fprintf(stderr, "meshsmooth-studio: %s\n", res.message.c_str());
      if (scripted) return 2;
    }
  }
  bool script_done = false;
  while (!finished_ && !doc_.quit_requested) {
    if (glfwWindowShouldClose(window_)) {
      if (scripted || !doc_.has_mesh() || !doc_.dirty()) break;
      glfwSetWindowShouldClose(window_, GLFW_FALSE);  // ask first: unsaved work
      confirm_quit_ = true;
    }
    // While a full picture builds up, the next frame draws its next chunks at once.
    if (scripted || progressive_.in_progress())
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(0.1);
    const auto frame_start = std::chrono::steady_clock::now();
    const uint64_t points_rev = seen_.points;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();

    std::vector<Command> commands;
    while (!g_dropped.empty()) {
      commands.push_back(make(CommandKind::Open, g_dropped.front()));
      g_dropped.pop_front();
    }
    if (doc_.view.show_panels) draw_panels(doc_, ui_, commands);
    handle_keys(commands);
    doc_.view.viewport3d = views().back().viewport();
    handle_viewport_input(commands);
    const uint64_t topology = doc_.revisions().topology;
    doc_.poll_job();
    if (!scripted && doc_.has_mesh() && doc_.revisions().topology != topology)
      add_recent(ui_.recent_files, doc_.path());
    for (const Command& c : commands) request(c);
    if (doc_.playing && doc_.has_mesh() && !doc_.busy()) {
      Command step;
      step.kind = CommandKind::Step;
      step.n = 1;
      apply(doc_, step);
    }
    // Script commands start once the UI has laid itself out (two frames), one per frame.
    if (scripted && frames_ >= 2 && !script_done) {
      script_done = !run_script_step();
      if (script_done && exit_code_ != 0) break;
    }
    if (doc_.view.fit_requested && doc_.has_mesh()) {
      if (is3d()) {
        auto [c, radius] = bounding_sphere(doc_.mesh());
        doc_.view.camera3d.fit(c, radius, views().back().viewport());
      }
      auto b = mesh_bounds(doc_.mesh());
      doc_.view.camera.fit(b[0], b[1], views().back().viewport());
      doc_.view.fit_requested = false;
    }
    const auto upload_start = std::chrono::steady_clock::now();
    sync_renderer();
    if (options_.timing && seen_.points != points_rev) glFinish();
    // The re-upload's time comes off this frame's budget of full-redraw chunks.
    upload_ms_this_frame_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - upload_start)
            .count();
    if (options_.timing && seen_.points != points_rev) upload_ms_.push_back(upload_ms_this_frame_);
    draw_overlays();
    draw_help();
    draw_confirmations();
    draw_error_banner(views().front());
    draw_frame();
    glfwSwapBuffers(window_);
    if (options_.timing) {
      glFinish();
      double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start)
              .count();
      (seen_.points != points_rev ? upload_frame_ms_ : frame_ms_[int(last_kind_)]).push_back(ms);
      if (std::getenv("MESHSMOOTH_STUDIO_FRAME_LOG")) {
        if (last_kind_ == FrameKind::Building || last_kind_ == FrameKind::Full)
          std::fprintf(stderr, "frame %d: %.1f ms (%zu chunks drawn in %.1f ms)\n", frames_, ms,
                       last_step_.chunks, last_step_.draw_ms);
        else
          std::fprintf(stderr, "frame %d: %.1f ms\n", frames_, ms);
      }
    }
    ++frames_;
    if (scripted && script_done) break;
  }
  doc_.cancel_job();
  doc_.finish_job();
  if (options_.timing) print_timing();
  return exit_code_;
}

void Studio::print_timing() const {
  auto summary = [](const char* what, std::vector<double> v) {
    if (v.empty()) return;
    std::sort(v.begin(), v.end());
    double sum = 0;
    for (double x : v) sum += x;
    std::fprintf(stderr,
                 "timing: %-22s n=%-5zu mean %8.2f ms  median %8.2f  p95 %8.2f  max %8.2f\n", what,
                 v.size(), sum / double(v.size()), v[v.size() / 2],
                 v[std::min(v.size() - 1, size_t(double(v.size()) * 0.95))], v.back());
  };
  if (doc_.has_mesh())
    std::fprintf(stderr, "timing: %zu nodes, %zu elements, %zu display triangles\n",
                 doc_.mesh().num_nodes(), doc_.mesh().num_elements(), renderer_->num_triangles());
  summary("frame, cached mesh", frame_ms_[int(FrameKind::Cached)]);
  summary("frame, coarse mesh", frame_ms_[int(FrameKind::Coarse)]);
  // The first full frames build fonts and upload the mesh: not steady-state.
  const std::vector<double>& full = frame_ms_[int(FrameKind::Full)];
  summary("frame, full redraw",
          full.size() > 3 ? std::vector<double>(full.begin() + 3, full.end()) : full);
  summary("frame, full building up", frame_ms_[int(FrameKind::Building)]);
  summary("frame with upload", upload_frame_ms_);
  summary("full picture complete", pass_ms_);
  if (!pass_frames_.empty()) {
    std::vector<double> f = pass_frames_;
    std::sort(f.begin(), f.end());
    std::fprintf(stderr, "timing: full picture frames    n=%-5zu median %.0f  max %.0f\n", f.size(),
                 f[f.size() / 2], f.back());
  }
  summary("upload after change", upload_ms_);
}

}  // namespace

int run_studio(const StudioOptions& options) {
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) {
    std::fprintf(stderr,
                 "meshsmooth-studio: cannot open a window (no usable display); use the "
                 "command-line tool instead: meshsmooth --help\n");
    return 1;
  }
  const bool scripted = !options.script_path.empty();
  Settings settings;
  const std::string config = scripted ? "" : settings_path();
  std::string warning;
  if (!config.empty()) settings = load_settings(config, &warning);
  if (!warning.empty()) std::fprintf(stderr, "meshsmooth-studio: %s\n", warning.c_str());
  const int width = options.size_given || scripted ? options.width : settings.width;
  const int height = options.size_given || scripted ? options.height : settings.height;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, "meshsmooth studio", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr,
                 "meshsmooth-studio: cannot create an OpenGL 3.3 window; use the command-line "
                 "tool instead: meshsmooth --help\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(options.script_path.empty() ? 1 : 0);
  glfwSetDropCallback(window, on_drop);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // layout is fixed; settings live in our own file
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int code = 0;
  try {
    Studio studio(window, options, settings);
    code = studio.run();
    std::string error;
    if (!config.empty() && !save_settings(studio.settings(), config, &error))
      std::fprintf(stderr, "meshsmooth-studio: settings not saved: %s\n", error.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "meshsmooth-studio: internal error: %s\n", e.what());
    code = 1;
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

}  // namespace ms::studio
