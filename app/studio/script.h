// Script mode: one command a line, parsed into the same Commands the UI issues.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "app/studio/commands.h"

namespace meshsmooth::studio {

/// One line of a script as a Command; std::nullopt for blank lines and '#' comments. Throws
/// std::invalid_argument with a message (without the line number) for an unknown command or bad
/// arguments.
std::optional<Command> parse_script_line(const std::string& line);

/// The script line that reads back as `c` (parse_script_line(*script_text(c)) runs the same
/// command): the session recorder's output. std::nullopt for the commands the UI alone issues
/// (toggle pin, play, pause, cancel) and for a path holding '#' (a script line's comment).
/// Numbers are written with 17 significant digits, so they read back exactly.
std::optional<std::string> script_text(const Command& c);

/// Lines that steer the window rather than the document.
enum class ScriptDirective {
  Command,      ///< `command` through the command path
  Frames,       ///< "frames N": draw N frames before the next line
  Interactive,  ///< "interactive on|off": later commands go through the UI's confirmations
  WaitAnswer,   ///< "wait-answer": hold until a confirmation has been answered (by a person, or
                ///< keys sent by a test)
  Drop,         ///< "drop PATH": as if PATH were dropped onto the window
  WaitFile,     ///< "wait-file PATH": hold until PATH exists (a test driving the window with
                ///< keys says it is done), at most kWaitSeconds
  Background,   ///< "background on|off": engine jobs and opens run as in the window
};

/// How long "wait-file" and "wait-answer" hold before the script fails.
constexpr double kWaitSeconds = 60;
/// Bounds of the script's counts: frames to draw, chunks a frame (a step's cycles: kMaxCycles).
constexpr long kMaxFrames = 100000, kMaxChunks = 1000000;

struct ScriptLine {
  int line = 0;  ///< 1-based line number in the file
  Command command;
  int wait_frames = 0;  ///< "frames N": draw N frames before the next line (no command)
  ScriptDirective directive = ScriptDirective::Command;
  bool on = false;   ///< interactive on|off, background on|off
  std::string path;  ///< drop PATH, wait-file PATH
};

/// Parses a whole script file. Throws MeshError "FILE:LINE: what" on the first bad line.
std::vector<ScriptLine> read_script(const std::string& path);

/// The script commands with their arguments (from the command table) and the window's own
/// lines, for --help and the docs.
const std::string& script_usage();

}  // namespace meshsmooth::studio
