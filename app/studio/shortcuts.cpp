#include "app/studio/shortcuts.h"

// GL comes from render/gl.h (libepoxy) only; GLFW must not include a system GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace meshsmooth::studio {

namespace {
Command make(CommandKind k) {
  Command c;
  c.kind = k;
  return c;
}
Command toggle(CommandKind k) {
  Command c = make(k);
  c.n = -1;
  return c;
}
Command step(long n) {
  Command c = make(CommandKind::Step);
  c.n = n;
  return c;
}
}  // namespace

const std::vector<Shortcut>& shortcuts() {
  static const std::vector<Shortcut> list = {
      {GLFW_KEY_F, 0, "F", "fit the mesh to the view", make(CommandKind::Fit)},
      {GLFW_KEY_Z, GLFW_MOD_CONTROL, "Ctrl+Z", "undo (cycle or pin edit)", make(CommandKind::Undo)},
      {GLFW_KEY_Y, GLFW_MOD_CONTROL, "Ctrl+Y", "redo", make(CommandKind::Redo)},
      {GLFW_KEY_LEFT, 0, "Left", "back one step in the history", make(CommandKind::Undo)},
      {GLFW_KEY_RIGHT, 0, "Right", "forward one step in the history", make(CommandKind::Redo)},
      {GLFW_KEY_S, 0, "S", "one smoothing cycle", step(1)},
      {GLFW_KEY_S, GLFW_MOD_SHIFT, "Shift+S", "ten smoothing cycles", step(10)},
      {GLFW_KEY_SPACE, 0, "Space", "play / pause (cycles run continuously)",
       make(CommandKind::TogglePlay)},
      {GLFW_KEY_R, GLFW_MOD_CONTROL, "Ctrl+R", "reset to the original positions",
       make(CommandKind::Reset)},
      {GLFW_KEY_B, 0, "B", "pin all boundary nodes", make(CommandKind::PinBoundary)},
      {GLFW_KEY_U, 0, "U", "unpin all nodes", make(CommandKind::UnpinAll)},
      {GLFW_KEY_P, 0, "P", "pin the selected nodes", make(CommandKind::PinSelection)},
      {GLFW_KEY_P, GLFW_MOD_SHIFT, "Shift+P", "unpin the selected nodes",
       make(CommandKind::UnpinSelection)},
      {GLFW_KEY_G, 0, "G", "ghost of the original edges on/off", toggle(CommandKind::ShowGhost)},
      {GLFW_KEY_E, 0, "E", "element edges on/off", toggle(CommandKind::ShowEdges)},
      {GLFW_KEY_Q, GLFW_MOD_CONTROL, "Ctrl+Q", "quit (asks when work is not exported)",
       make(CommandKind::Quit)},
      {GLFW_KEY_ESCAPE, 0, "Esc", "clear the selection and the highlighted range",
       make(CommandKind::ClearSelection)},
  };
  return list;
}

}  // namespace meshsmooth::studio
