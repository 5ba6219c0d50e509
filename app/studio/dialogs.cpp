#include "app/studio/dialogs.h"

// GL comes from render/gl.h (libepoxy) only; GLFW must not include a system GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <system_error>

#include "app/studio/shortcuts.h"

namespace meshsmooth::studio {

namespace {

Command make(CommandKind k, std::string text) {
  Command c;
  c.kind = k;
  c.text = std::move(text);
  return c;
}

// A key answers unless a text field has the keyboard.
bool key(int k) {
  return !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed(k, false);
}

void centre_next_window() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                          ImGuiCond_Always, ImVec2(0.5f, 0.5f));
}

}  // namespace

void Dialogs::request(Document& doc, const Command& c) {
  const bool may_ask =
      c.kind == CommandKind::Open || c.kind == CommandKind::Quit || c.kind == CommandKind::Export;
  if (may_ask && asking()) return;  // one question at a time
  if (c.kind == CommandKind::Open && doc.has_mesh() && doc.dirty()) {
    pending_open_ = c;
    return;
  }
  if (c.kind == CommandKind::Quit && doc.has_mesh() && doc.dirty()) {
    confirm_quit_ = true;
    return;
  }
  if (c.kind == CommandKind::Export) {
    overwritten_ = export_targets_present(c.text);
    if (!overwritten_.empty()) {
      confirm_overwrite_ = c.text;
      return;
    }
  }
  apply(doc, c);
}

void Dialogs::draw(Document& doc, UiState& ui) {
  if (confirm_overwrite_)
    draw_overwrite(doc);
  else
    draw_unsaved(doc, ui);
}

void Dialogs::draw_overwrite(Document& doc) {
  ImGui::OpenPopup("Overwrite?");
  centre_next_window();
  if (!ImGui::BeginPopupModal("Overwrite?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  for (const std::string& path : overwritten_) ImGui::Text("%s exists.", path.c_str());
  ImGui::TextUnformatted(overwritten_.size() > 1 ? "Overwrite them?" : "Overwrite it?");
  const bool overwrite = ImGui::Button("Overwrite (O)") || key(GLFW_KEY_O);
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel (Esc)") || key(GLFW_KEY_ESCAPE);
  if (overwrite) apply(doc, make(CommandKind::Export, *confirm_overwrite_));
  if (overwrite || cancel) {
    confirm_overwrite_.reset();
    ++answered_;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void Dialogs::answer_unsaved() {
  pending_open_.reset();
  confirm_quit_ = false;
  ++answered_;
  ImGui::CloseCurrentPopup();
}

void Dialogs::draw_unsaved(Document& doc, UiState& ui) {
  if (pending_open_ || confirm_quit_) ImGui::OpenPopup("Unsaved changes");
  centre_next_window();
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize))
    return;
  ImGui::Text("%s has changes that are not exported (cycle %ld).", doc.path().c_str(), doc.cycle());
  ImGui::TextUnformatted(pending_open_ ? "Open another mesh and drop them?"
                                       : "Quit and drop them?");
  ImGui::SetNextItemWidth(360);
  ImGui::InputText("export to", ui.export_path, sizeof ui.export_path);
  if (ImGui::Button("Export, then continue") && ui.export_path[0]) {
    if (apply(doc, make(CommandKind::Export, ui.export_path)).ok) {
      const std::optional<Command> open = pending_open_;
      if (confirm_quit_) doc.quit_requested = true;
      answer_unsaved();
      if (open) apply(doc, *open);
    }
  }
  ImGui::SameLine();
  if (ImGui::Button(pending_open_ ? "Discard and open (D)" : "Discard and quit (D)") ||
      key(GLFW_KEY_D)) {
    if (pending_open_) apply(doc, *pending_open_);
    if (confirm_quit_) doc.quit_requested = true;
    answer_unsaved();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel (Esc)") || key(GLFW_KEY_ESCAPE)) answer_unsaved();
  ImGui::EndPopup();
}

void Dialogs::draw_error_banner(const Document& doc, const Region& r) {
  size_t errors = 0;
  const LogLine* last = nullptr;
  for (const LogLine& l : doc.log_lines())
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

void draw_help(UiState& ui) {
  if (!ui.show_help) return;
  centre_next_window();
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::Begin("Shortcuts (? closes)", &ui.show_help, ImGuiWindowFlags_AlwaysAutoResize);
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

}  // namespace meshsmooth::studio
