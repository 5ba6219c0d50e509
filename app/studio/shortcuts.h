// The one list of keyboard shortcuts: the key handler and the help overlay both read it.
#pragma once
#include <vector>

#include "app/studio/commands.h"

namespace meshsmooth::studio {

struct Shortcut {
  int key;           ///< GLFW key code
  int mods;          ///< GLFW modifier bits that must be held (exactly)
  const char* keys;  ///< as shown in the help
  const char* what;
  Command command;
};

const std::vector<Shortcut>& shortcuts();

}  // namespace meshsmooth::studio
