#include "app/studio/script_runner.h"

#include <cstdio>
#include <filesystem>

namespace meshsmooth::studio {

bool ScriptRunner::step(Document& doc, Dialogs& dialogs) {
  if (doc.pending_screenshot) return true;  // until the frame with the complete picture
  if (next_ >= lines_.size() && wait_frames_ == 0 && !waiting_answer_ && waiting_file_.empty())
    return false;
  if (wait_frames_ > 0) {
    --wait_frames_;
    return true;
  }
  if (!waiting_file_.empty()) {
    std::error_code ec;
    if (!std::filesystem::exists(waiting_file_, ec)) {
      const double waited =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - waiting_since_).count();
      if (waited < kWaitFileSeconds) return true;
      std::fprintf(stderr, "meshsmooth-studio: %s: wait-file %s: not there after %.0f s\n",
                   path_.c_str(), waiting_file_.c_str(), kWaitFileSeconds);
      exit_code_ = 2;
      return false;
    }
    waiting_file_.clear();
  }
  if (waiting_answer_) {
    if (dialogs.answered() <= answers_seen_ || dialogs.asking()) return true;
    answers_seen_ = dialogs.answered();
    waiting_answer_ = false;
  }
  if (next_ >= lines_.size()) return false;
  const ScriptLine& line = lines_[next_++];
  if (line.directive != ScriptDirective::Command) {
    run_directive(line);
    return true;
  }
  return run_command(doc, dialogs, line);
}

void ScriptRunner::run_directive(const ScriptLine& line) {
  switch (line.directive) {
    case ScriptDirective::Frames:
      wait_frames_ = line.wait_frames - 1;
      break;
    case ScriptDirective::Interactive:
      interactive_ = line.on;
      break;
    case ScriptDirective::WaitAnswer:
      waiting_answer_ = true;
      break;
    case ScriptDirective::Drop:
      drop_(line.path);
      break;
    case ScriptDirective::WaitFile:
      waiting_file_ = line.path;
      waiting_since_ = std::chrono::steady_clock::now();
      break;
    case ScriptDirective::Command:
      break;
  }
}

bool ScriptRunner::run_command(Document& doc, Dialogs& dialogs, const ScriptLine& line) {
  if (interactive_ && line.command.kind != CommandKind::Print) {
    // As if the user had asked: confirmations may open; failures go to the log and the banner.
    dialogs.request(doc, line.command);
    return true;
  }
  const CommandResult res = apply(doc, line.command);
  if (!res.ok) {
    std::fprintf(stderr, "meshsmooth-studio: %s:%d: %s\n", path_.c_str(), line.line,
                 res.message.c_str());
    exit_code_ = 2;
    return false;
  }
  if (!res.message.empty()) std::fprintf(stderr, "meshsmooth-studio: %s\n", res.message.c_str());
  if (!res.output.empty()) {
    // stdout holds only print's JSON lines; a failed write fails the script (issue 15).
    if (std::printf("%s\n", res.output.c_str()) < 0 || std::fflush(stdout) != 0) {
      std::fprintf(stderr, "meshsmooth-studio: %s:%d: cannot write to stdout\n", path_.c_str(),
                   line.line);
      exit_code_ = 2;
      return false;
    }
  }
  return true;
}

}  // namespace meshsmooth::studio
