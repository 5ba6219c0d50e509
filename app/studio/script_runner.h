// Script mode's runner: a script's lines one a frame, each command through the command path (or,
// after "interactive on", through the dialogs' request path as if the user had asked), and the
// window's own lines: frames, interactive, wait-answer, drop, wait-file, background.
#pragma once
#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "app/studio/dialogs.h"
#include "app/studio/script.h"

namespace meshsmooth::studio {

class ScriptRunner {
 public:
  /// `drop` does what a file dropped onto the window does.
  ScriptRunner(const std::vector<ScriptLine>& lines, std::string path,
               std::function<void(const std::string&)> drop)
      : lines_(lines), path_(std::move(path)), drop_(std::move(drop)) {}

  /// Runs the next line, or waits (frames, an open question, a screenshot not yet taken).
  /// Returns false when the script is done or a command failed (exit_code() 2, the failure
  /// printed as PATH:LINE: message).
  bool step(Document& doc, Dialogs& dialogs);
  int exit_code() const { return exit_code_; }
  /// The next line waits for a background job (background on).
  bool waiting_for_job(const Document& doc) const { return background_ && doc.busy(); }

 private:
  /// Runs a window line; false when it failed (fail()).
  bool run_directive(Document& doc, const Dialogs& dialogs, const ScriptLine& line);
  /// Reports `message` as PATH:LINE: message for the line that runs or waits, exit code 2;
  /// returns false.
  bool fail(const std::string& message);
  /// Background mode: prints the log lines added since the last call (a finished job's), and
  /// fails on an error among them.
  bool print_job_log(const Document& doc);
  bool run_command(Document& doc, Dialogs& dialogs, const ScriptLine& line);

  const std::vector<ScriptLine>& lines_;
  std::string path_;
  std::function<void(const std::string&)> drop_;
  size_t next_ = 0;
  int wait_frames_ = 0;
  bool interactive_ = false;  ///< commands go through Dialogs::request()
  bool background_ = false;   ///< engine jobs run in the background; lines wait for them
  int line_ = 0;              ///< the line that runs or waits
  size_t log_seen_ = 0;       ///< log lines already printed (background jobs log as they end)
  bool waiting_answer_ = false;
  /// wait-file: the path held for, and since when.
  std::string waiting_file_;
  std::chrono::steady_clock::time_point waiting_since_;
  // A wait-answer holds until one more question has been answered than it had seen, so an
  // answer that came before the line still counts.
  unsigned answers_seen_ = 0;
  int exit_code_ = 0;
};

}  // namespace meshsmooth::studio
