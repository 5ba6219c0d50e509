// The window: GLFW + Dear ImGui + the mesh renderer around a Document. Input and panels become
// Commands (viewport_input.h, panels); the frame loop passes them through the dialogs
// (dialogs.h), runs a script's lines (script_runner.h), draws (frame.h), and fulfils screenshot
// requests.
#pragma once
#include <string>
#include <vector>

#include "app/studio/script.h"

namespace meshsmooth::studio {

struct StudioOptions {
  std::string mesh_path;
  std::string script_path;
  std::vector<ScriptLine> script;
  int width = 1280, height = 800;
  bool size_given = false;  ///< --size on the command line (else the saved window size)
  bool timing = false;      ///< print frame and upload timings at exit (--timing)
  std::string record_path;  ///< --record FILE: the session's commands as a script (recorder.h)
};

/// Opens the window and runs until quit. Returns the process exit code: 0, 1 when no window can be
/// opened, 2 when a script command fails.
int run_studio(const StudioOptions& options);

}  // namespace meshsmooth::studio
