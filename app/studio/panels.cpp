// The sidebar: each panel is a function of the document that emits commands.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/studio/ui_state.h"
#include "core/io/io.h"

namespace meshsmooth::studio {

namespace {

ImU32 to_imgui(render::Rgb c) {
  return IM_COL32(int(std::lround(c.r * 255)), int(std::lround(c.g * 255)),
                  int(std::lround(c.b * 255)), 255);
}

Command cmd(CommandKind k, std::string text = {}) {
  Command c;
  c.kind = k;
  c.text = std::move(text);
  return c;
}

// Record (in the History panel): the session from here on as a script (--record's file,
// recorder.h), or Stop.
void record_controls(UiState& ui) {
  if (!ui.recording.empty()) {
    ImGui::Text("recording to %s", ui.recording.c_str());
    ImGui::SameLine();
    if (ImGui::Button("Stop")) ui.record_stop = true;
    return;
  }
  ImGui::SetNextItemWidth(-60);
  ImGui::InputText("##record", ui.record_path, sizeof ui.record_path);
  ImGui::SameLine();
  if (ImGui::Button("Record") && ui.record_path[0]) ui.record_request = ui.record_path;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "write every command from now on as a script that --script replays (same "
        "exported bytes); starts from the mesh as opened");
}

void file_panel(const Document& doc, UiState& ui, std::vector<Command>& out) {
  if (!ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextUnformatted(doc.has_mesh() ? doc.path().c_str() : "(no mesh)");
  if (doc.has_mesh() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", doc.path().c_str());
  if (doc.busy() && doc.job_label().rfind("reading ", 0) == 0) {
    // Reading has no partial progress to show: an indeterminate bar that moves.
    ImGui::ProgressBar(float(std::fmod(ImGui::GetTime(), 1.0)), ImVec2(-70, 0),
                       doc.job_label().c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) out.push_back(cmd(CommandKind::Cancel));
  }
  if (doc.dirty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.7f, 0.2f, 1), "(unsaved)");
  }
  ImGui::SetNextItemWidth(-60);
  bool enter = ImGui::InputText("##open", ui.open_path, sizeof ui.open_path,
                                ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if ((ImGui::Button("Open") || enter) && ui.open_path[0])
    out.push_back(cmd(CommandKind::Open, ui.open_path));
  if (!ui.recent_files.empty() && ImGui::BeginCombo("Recent", nullptr, ImGuiComboFlags_NoPreview)) {
    for (const std::string& f : ui.recent_files)
      if (ImGui::Selectable(f.c_str())) out.push_back(cmd(CommandKind::Open, f));
    ImGui::EndCombo();
  }
  if (!doc.has_mesh()) return;
  if (ui.export_for != doc.path()) {  // a new mesh: suggest NAME-smoothed.EXT next to it
    ui.export_for = doc.path();
    std::string p = doc.path();
    size_t dot = p.find_last_of('.'), slash = p.find_last_of('/');
    std::string stem = dot != std::string::npos && (slash == std::string::npos || dot > slash)
                           ? p.substr(0, dot)
                           : p;
    std::string ext = file_extension(p).empty() ? "off" : file_extension(p);
    std::snprintf(ui.export_path, sizeof ui.export_path, "%s-smoothed.%s", stem.c_str(),
                  ext.c_str());
  }
  ImGui::SetNextItemWidth(-60);
  ImGui::InputText("##export", ui.export_path, sizeof ui.export_path);
  ImGui::SameLine();
  // The window asks before overwriting an existing file (dialogs.cpp's request()).
  if (ImGui::Button("Export") && ui.export_path[0])
    out.push_back(cmd(CommandKind::Export, ui.export_path));
  // Every format the writer knows, as one click on the extension.
  for (const std::string& ext : supported_extensions()) {
    if (ImGui::SmallButton(("." + ext).c_str())) {
      std::string p = ui.export_path;
      size_t dot = p.find_last_of('.'), slash = p.find_last_of('/');
      if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) p.resize(dot);
      std::snprintf(ui.export_path, sizeof ui.export_path, "%s.%s", p.c_str(), ext.c_str());
    }
    ImGui::SameLine();
  }
  ImGui::TextDisabled("pins: NAME.pins");
  ImGui::SetNextItemWidth(-90);
  ImGui::InputText("##shot", ui.screenshot_path, sizeof ui.screenshot_path);
  ImGui::SameLine();
  if (ImGui::Button("Screenshot") && ui.screenshot_path[0])
    out.push_back(cmd(CommandKind::Screenshot, ui.screenshot_path));
}

void view_panel(const Document& doc, std::vector<Command>& out) {
  if (!ImGui::CollapsingHeader("View")) return;
  const ViewState& v = doc.view;
  if (ImGui::BeginCombo("Colour map", render::colormap_name(v.colormap))) {
    for (render::ColorMapId id : render::all_colormaps())
      if (ImGui::Selectable(render::colormap_name(id), id == v.colormap))
        out.push_back(cmd(CommandKind::SetColormap, render::colormap_name(id)));
    ImGui::EndCombo();
  }
  bool reversed = v.reversed;
  if (ImGui::Checkbox("Reversed", &reversed)) {
    Command c = cmd(CommandKind::SetReversed);
    c.n = reversed;
    out.push_back(c);
  }
  ImGui::SameLine();
  bool edges = v.show_edges;
  if (ImGui::Checkbox("Edges", &edges)) {
    Command c = cmd(CommandKind::ShowEdges);
    c.n = edges;
    out.push_back(c);
  }
  int mode = int(v.range.mode);
  const char* modes[] = {"1st-99th percentile", "fixed [0, 1]", "typed"};
  if (ImGui::Combo("Range", &mode, modes, 3)) {
    Command c = cmd(CommandKind::SetRange, mode == 0 ? "auto" : mode == 1 ? "unit" : "fixed");
    auto r = doc.color_range();
    c.a = r[0];
    c.b = r[1];
    out.push_back(c);
  }
  if (v.range.mode == render::ColorRange::Mode::Fixed) {
    float lohi[2] = {float(v.range.lo), float(v.range.hi)};
    if (ImGui::InputFloat2("lo, hi", lohi) && lohi[0] < lohi[1]) {
      Command c = cmd(CommandKind::SetRange, "fixed");
      c.a = lohi[0];
      c.b = lohi[1];
      out.push_back(c);
    }
  }
  int nodes = int(v.nodes);
  const char* node_modes[] = {"none", "marked", "all"};
  if (ImGui::Combo("Nodes", &nodes, node_modes, 3))
    out.push_back(cmd(CommandKind::ShowNodes, node_modes[nodes]));
  bool ghost = v.ghost, split = v.split;
  if (ImGui::Checkbox("Ghost of original (G)", &ghost)) {
    Command c = cmd(CommandKind::ShowGhost);
    c.n = ghost;
    out.push_back(c);
  }
  ImGui::SameLine();
  if (ImGui::Checkbox("Before | now", &split)) {
    Command c = cmd(CommandKind::SplitView);
    c.n = split;
    out.push_back(c);
  }
  if (doc.has_mesh() && doc.mesh().dim == 3) {
    bool features = v.show_features;
    if (ImGui::Checkbox("Feature lines", &features)) {
      Command c = cmd(CommandKind::ShowFeatures);
      c.n = features;
      out.push_back(c);
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "the edges nodes slide along (red), and the corners where they stay (white): from "
          "feature-angle, feature-min-quality and boundary");
  }
  if (ImGui::Button("Fit (F)")) out.push_back(cmd(CommandKind::Fit));
  ImGui::SameLine();
  ImGui::TextDisabled("? shows all shortcuts");
  if (doc.has_mesh()) draw_color_bar(doc, ImGui::GetContentRegionAvail().x, 16);
}

void pins_panel(const Document& doc, std::vector<Command>& out) {
  if (!ImGui::CollapsingHeader("Pins and selection")) return;
  size_t pinned = std::count(doc.mesh().pinned.begin(), doc.mesh().pinned.end(), uint8_t(1));
  ImGui::Text("%zu pinned, %zu selected", pinned, doc.num_selected());
  if (ImGui::Button("Pin boundary")) out.push_back(cmd(CommandKind::PinBoundary));
  ImGui::SameLine();
  if (ImGui::Button("Unpin all")) out.push_back(cmd(CommandKind::UnpinAll));
  if (ImGui::Button("Pin selection")) out.push_back(cmd(CommandKind::PinSelection));
  ImGui::SameLine();
  if (ImGui::Button("Unpin selection")) out.push_back(cmd(CommandKind::UnpinSelection));
  ImGui::SameLine();
  if (ImGui::Button("Clear")) out.push_back(cmd(CommandKind::ClearSelection));
  if (doc.mesh().dim == 3)
    ImGui::TextDisabled(
        "click a node: pin/unpin; drag: orbit;\nShift+drag, right drag: pan; scroll: "
        "zoom;\nselect nodes by quality range (histogram)");
  else
    ImGui::TextDisabled("click a node: pin/unpin; drag: box select\n(Shift adds, Ctrl removes)");
}

void history_panel(const Document& doc, UiState& ui, std::vector<Command>& out) {
  if (!ImGui::CollapsingHeader("History")) return;
  record_controls(ui);
  ImGui::Text("cycle %ld; %zu back, %zu forward", doc.cycle(), doc.undo_depth(), doc.redo_depth());
  if (ImGui::Button("Undo (Ctrl+Z)")) out.push_back(cmd(CommandKind::Undo));
  ImGui::SameLine();
  if (ImGui::Button("Redo (Ctrl+Y)")) out.push_back(cmd(CommandKind::Redo));
  const auto& stack = doc.undo_stack();
  for (size_t i = stack.size(); i-- > 0 && stack.size() - i <= 8;)
    ImGui::BulletText("%s", stack[i].label.c_str());
}

// The log at the bottom of the sidebar, always in view: the latest lines, wrapped, scrolled to
// the end.
void log_panel(const Document& doc, float height) {
  ImGui::BeginChild("log", ImVec2(0, height), true);
  for (const LogLine& l : doc.log_lines()) {
    ImVec4 colour = l.level == LogLine::Level::Error     ? ImVec4(1, 0.4f, 0.4f, 1)
                    : l.level == LogLine::Level::Warning ? ImVec4(1, 0.8f, 0.3f, 1)
                                                         : ImVec4(0.85f, 0.85f, 0.85f, 1);
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    ImGui::TextWrapped("%s", l.text.c_str());
    ImGui::PopStyleColor();
  }
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
}

}  // namespace

void draw_color_bar(const Document& doc, float width, float height) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImVec2 p = ImGui::GetCursorScreenPos();
  const int steps = 64;
  for (int i = 0; i < steps; ++i) {
    float x0 = p.x + width * i / steps, x1 = p.x + width * (i + 1) / steps;
    render::Rgb c = render::colormap_at(doc.view.colormap, (i + 0.5) / steps, doc.view.reversed);
    dl->AddRectFilled(ImVec2(x0, p.y), ImVec2(x1, p.y + height), to_imgui(c));
  }
  ImGui::Dummy(ImVec2(width, height));
  auto r = doc.color_range();
  ImGui::Text("%.3f", r[0]);
  ImGui::SameLine(width * 0.5f - 20);
  ImGui::Text("%.3f", 0.5 * (r[0] + r[1]));
  char hi[32];
  std::snprintf(hi, sizeof hi, "%.3f", r[1]);
  ImGui::SameLine(width - ImGui::CalcTextSize(hi).x);
  ImGui::TextUnformatted(hi);
  ImVec2 q = ImGui::GetCursorScreenPos();
  dl->AddRectFilled(q, ImVec2(q.x + height, q.y + height), to_imgui(render::kInvalidColor));
  ImGui::Dummy(ImVec2(height, height));
  ImGui::SameLine();
  ImGui::TextUnformatted("invalid (q <= 0)");
}

void draw_panels(const Document& doc, UiState& ui, std::vector<Command>& out) {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(ui.sidebar_width, io.DisplaySize.y));
  ImGui::Begin("meshsmooth", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  // The panels scroll in their own child above the log, which stays in view. What a session
  // needs all the time is open (file, smoothing, histogram, statistics: 1600x1000 shows them
  // whole); view, pins and history open on a click; the inspector is a window of its own.
  const float log_height = 4 * ImGui::GetTextLineHeightWithSpacing() + 8;
  ImGui::BeginChild("panels", ImVec2(0, -(log_height + ImGui::GetStyle().ItemSpacing.y)));
  file_panel(doc, ui, out);
  if (doc.has_mesh()) {
    refresh_quality_views(doc, ui);
    smoothing_panel(doc, ui, out);
    histogram_panel(doc, ui, out);
    statistics_panel(doc, ui, out);
    worst_panel(doc, ui, out);
  }
  view_panel(doc, out);
  if (doc.has_mesh()) {
    pins_panel(doc, out);
    history_panel(doc, ui, out);
  }
  ImGui::EndChild();
  log_panel(doc, log_height);
  ImGui::End();
  if (doc.has_mesh()) {
    inspector_panel(doc, ui, out);
    comparison_panel(doc, ui, out);
  }
}

}  // namespace meshsmooth::studio
