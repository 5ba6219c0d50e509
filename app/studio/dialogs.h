// The window's questions and notices: "overwrite?" before an export over an existing file,
// "unsaved changes" before an open or a quit would drop work, the error banner, and the
// shortcut help. Commands from the user pass through request(), which asks first where needed.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "app/studio/commands.h"
#include "app/studio/ui_state.h"
#include "app/studio/view_layout.h"

namespace meshsmooth::studio {

class Dialogs {
 public:
  /// Applies a command from the user (panels, keys, mouse, drops, interactive script lines):
  /// first asks where it would drop unsaved work or overwrite a file; one question at a time.
  void request(Document& doc, const Command& c);
  /// The window's close button was pressed with unsaved work.
  void ask_quit() { confirm_quit_ = true; }
  /// A question is open.
  bool asking() const { return pending_open_ || confirm_quit_ || confirm_overwrite_; }
  /// Questions answered so far (a script's wait-answer waits for the next).
  unsigned answered() const { return answered_; }
  /// The open question as a modal dialog. Both answer to keys as well as clicks (Esc cancels; O
  /// overwrites, D discards), unless a text field has the keyboard.
  void draw(Document& doc, UiState& ui);
  /// The latest error over the viewport `r`, until the next one or a click on it.
  void draw_error_banner(const Document& doc, const Region& r);

 private:
  void draw_overwrite(Document& doc);
  void draw_unsaved(Document& doc, UiState& ui);
  void answer_unsaved();

  std::optional<Command> pending_open_;           ///< an Open waiting for "discard?"
  std::optional<std::string> confirm_overwrite_;  ///< an export path waiting for "overwrite?"
  std::vector<std::string> overwritten_;          ///< the files it would replace (mesh, pins)
  bool confirm_quit_ = false;
  unsigned answered_ = 0;
  size_t errors_seen_ = 0;  ///< errors in the log when the banner was last dismissed
};

/// The shortcuts overlay ('?'), from the list the key handler reads.
void draw_help(UiState& ui);

}  // namespace meshsmooth::studio
