// The single place where user intent becomes state changes. The keyboard, the mouse, the panels
// and the script mode all build a Command and hand it to apply(). GL-free.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "app/studio/document.h"

namespace meshsmooth::studio {

enum class CommandKind {
  Open,        ///< text: mesh path; on error the current mesh stays
  Export,      ///< text: output path (format by extension); also writes the pins file
  Screenshot,  ///< text: PNG path; taken after the next frame is drawn
  Quit,
  SetColormap,     ///< text: colour map name
  SetReversed,     ///< n: 0/1
  SetRange,        ///< text "auto" | "unit" | "fixed" with a, b
  ShowPanels,      ///< n: 0/1
  ShowEdges,       ///< n: 0/1, -1 toggles
  ShowGhost,       ///< n: 0/1 original edges over the current mesh, -1 toggles
  ShowFeatures,    ///< n: 0/1 a surface's feature lines and corners, -1 toggles
  SplitView,       ///< n: 0/1 original | now side by side
  ShowNodes,       ///< text: "none" | "marked" | "all"
  SetProgressive,  ///< n: chunks per frame of the full redraw (0 budget, -1 one frame)
  Fit,
  Pin,        ///< n: node index
  Unpin,      ///< n: node index
  TogglePin,  ///< n: node index
  PinBoundary,
  UnpinAll,
  PinSelection,
  UnpinSelection,
  LoadPins,     ///< text: pins file path
  SelectBox,    ///< world box (a, b)-(c, d), on a surface pixels of the 3D view (visible
                ///< nodes only); n: 0 replace, 1 add, 2 remove
  SelectRange,  ///< quality range [a, b]: highlights those elements and selects their nodes
  ClearSelection,
  Inspect,  ///< n: element shown in the SSO inspector, with its explanation (-1: none)
  Focus,    ///< n: element the view flies to, inspected, its movable nodes selected
  Undo,
  Redo,
  JumpToCycle,  ///< n: cycle number (back or forward through the history)
  SetOption,    ///< text: a smoothing option's key (core/smoother/option_table.h), value: its text
                ///< form, within the table's bounds
  Step,         ///< n: cycles (one undoable step)
  Finish,       ///< the worst-element pass now
  Run,          ///< the whole default run: cycles, worst-element pass, polish (one undo step)
  Compare,      ///< every method's default run from the current state, side by side
  Keep,         ///< text: a method of the comparison, whose result is taken (one undo step)
  Play,         ///< cycles run continuously, one per frame
  Pause,
  TogglePlay,
  Reset,           ///< back to the positions as loaded (undoable)
  Cancel,          ///< stops the running background cycles after the current one
  Print,           ///< text: stats | inspector | selection | pins | compare; one JSON line in the
                   ///< result's output
  HistogramRange,  ///< text: "data" (bins over the data's span) | "unit" (over [0, 1])
  HistogramLog,    ///< n: 0/1 bar heights by log(1 + count)
};

/// The most cycles one Step runs.
constexpr long kMaxCycles = 100000;

struct Command {
  CommandKind kind = CommandKind::Fit;
  std::string text;
  double a = 0, b = 0, c = 0, d = 0;
  long n = 0;
  std::string value;  ///< SetOption: the option's value as text
};

struct CommandResult {
  bool ok = true;
  std::string message;  ///< what happened, or what went wrong (one line)
  /// Print: one JSON line for stdout, so that a script's figures can be compared with the
  /// command line's (the statistics in the `meshsmooth stats --json` schema).
  std::string output;
};

/// How the script parser (script.cpp) reads a command's arguments into the Command.
enum class ScriptArgs {
  None,         ///< no argument
  Path,         ///< the rest of the line, spaces kept: text
  Word,         ///< one word: text
  OnOff,        ///< on|off (1|0, true|false): n
  Integer,      ///< n
  Number,       ///< a
  Interval,     ///< two numbers: a, b
  Box,          ///< four numbers: a, b, c, d
  ColourRange,  ///< auto|unit: text; or LO HI: text "fixed", a, b
  Chunks,       ///< on|off|N (N >= 1): n = 0 | -1 | N
  Cycles,       ///< [N] (N >= 1, default 1): n
};

/// One row of the command table: what a command needs before it runs, and what runs it.
struct CommandInfo {
  CommandKind kind;
  const char* word;  ///< its script word; nullptr for a command only the UI issues
  const char* args;  ///< the arguments as the usage shows them ("" for none)
  ScriptArgs script_args;
  bool needs_mesh;          ///< refused ("no mesh is open") without a mesh
  bool refused_while_busy;  ///< refused while a background job runs (it would race the job)
  CommandResult (*handler)(Document&, const Command&);  ///< runs once the checks passed
};

/// Every command, in the order the script usage lists them. Adding a command is one row here
/// (commands.cpp) and its handler. The smoothing options are one command, SetOption, whose
/// script words are the option table's keys (script.cpp).
const std::vector<CommandInfo>& command_table();

/// The row whose script word is `word`; nullptr if none.
const CommandInfo* find_command(std::string_view word);

/// Runs one command on the document: its row's checks (mesh, busy), then its handler. Never
/// throws for bad input: a failure is reported in the result (and the log), and the document
/// stays as it was.
CommandResult apply(Document& doc, const Command& cmd);

/// The pins file written next to an exported mesh: "out.off" -> "out.pins".
std::string pins_path_for(const std::string& mesh_path);

/// The files an export to `mesh_path` would replace: the mesh path and its pins file
/// (pins_path_for), those of them that exist. The overwrite question names them all, so that a
/// hand-written pins file is never silently replaced (issue 15).
std::vector<std::string> export_targets_present(const std::string& mesh_path);

/// Writes the ids (0-based node indices) of pinned nodes, one a line, after a comment header.
void write_pins(const Mesh& mesh, const std::string& path);
/// Reads a pins file: node indices one a line, '#' comments. Throws MeshError naming the line.
std::vector<size_t> read_pins(const std::string& path, size_t num_nodes);

}  // namespace meshsmooth::studio
