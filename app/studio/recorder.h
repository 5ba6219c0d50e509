// `meshsmooth-studio --record FILE`: every command the session runs, written as a script
// (script.h) that `--script FILE` replays to the same state and the same exported bytes. The
// command path calls it (Document::command_applied) for every command that succeeded, from the
// keys, the mouse, the panels, the dialogs or a script; cycles and opens that ran as
// background jobs are written once adopted, with the cycles actually run (a cancelled job's
// too). What is not a command is not recorded: the camera (so a surface's box select, which
// takes its box in view pixels, replays only under the same view).
#pragma once
#include <string>
#include <vector>

#include "app/studio/commands.h"

namespace meshsmooth::studio {

class SessionRecorder {
 public:
  /// Starts FILE afresh (written at once, so a path that cannot be written fails here: throws
  /// MeshError naming it).
  explicit SessionRecorder(std::string path);

  /// A command that succeeded on `doc` (after it ran). A background job's Step or Open waits
  /// for adopted_cycles() / adopted_open(); a pin toggle is written as the pin or unpin it was.
  void applied(const Document& doc, const Command& c);
  /// A background job's cycles were adopted: n of them.
  void adopted_cycles(long n);
  /// A background default run was adopted after `cycles` cycles: "run", and when it was
  /// cancelled, between "cycles N" lines that cut the replay's run at the same cycle
  /// (`cycle_limit`, the option's value, restored after it).
  void adopted_run(long cycles, bool cancelled, long cycle_limit);
  /// A background open was adopted: the mesh at `path` is the document's now.
  void adopted_open(const std::string& path);

  const std::vector<std::string>& lines() const { return lines_; }

 private:
  /// Appends a line (consecutive steps merge into one: "step 2" then "step 3" is "step 5", the
  /// same cycles) and rewrites the file atomically (core/io/atomic_file.h).
  void add(std::string line);
  void write() const;

  std::string path_;
  std::vector<std::string> lines_;
  long pending_steps_ = 0;  ///< cycles of the last line when it is a step
};

}  // namespace meshsmooth::studio
