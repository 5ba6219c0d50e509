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
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - waiting_since_).count();
  if (!waiting_file_.empty()) {
    std::error_code ec;
    if (!std::filesystem::exists(waiting_file_, ec)) {
      if (waited < kWaitSeconds) return true;
      return fail("wait-file " + waiting_file_ + ": not there after 60 s");
    }
    waiting_file_.clear();
  }
  if (waiting_answer_) {
    if (dialogs.answered() <= answers_seen_ || dialogs.asking()) {
      if (waited < kWaitSeconds) return true;
      return fail("wait-answer: no answer after 60 s");
    }
    answers_seen_ = dialogs.answered();
    waiting_answer_ = false;
  }
  if (background_ && doc.busy()) return true;  // the job's frames are drawn meanwhile
  if (background_ && !print_job_log(doc)) return false;
  if (next_ >= lines_.size()) return false;
  const ScriptLine& line = lines_[next_++];
  line_ = line.line;
  if (line.directive != ScriptDirective::Command) return run_directive(doc, dialogs, line);
  return run_command(doc, dialogs, line);
}

bool ScriptRunner::print_job_log(const Document& doc) {
  const std::vector<LogLine>& log = doc.log_lines();
  if (log_seen_ > log.size()) log_seen_ = 0;  // the log dropped its older half
  bool ok = true;
  for (size_t i = log_seen_; i < log.size(); ++i) {
    if (log[i].level == LogLine::Level::Error) {
      ok = fail(log[i].text);  // a background job failed: the script fails as a command would
      continue;
    }
    std::fprintf(stderr, "meshsmooth-studio: %s\n", log[i].text.c_str());
  }
  log_seen_ = log.size();
  return ok;
}

bool ScriptRunner::fail(const std::string& message) {
  std::fprintf(stderr, "meshsmooth-studio: %s:%d: %s\n", path_.c_str(), line_, message.c_str());
  exit_code_ = 2;
  return false;
}

bool ScriptRunner::run_directive(Document& doc, const Dialogs& dialogs, const ScriptLine& line) {
  switch (line.directive) {
    case ScriptDirective::Frames:
      wait_frames_ = line.wait_frames - 1;
      break;
    case ScriptDirective::Interactive:
      interactive_ = line.on;
      break;
    case ScriptDirective::WaitAnswer:
      // Nothing to wait for: no question open and none answered since the last wait.
      if (!dialogs.asking() && dialogs.answered() <= answers_seen_)
        return fail("wait-answer: no question is open");
      waiting_answer_ = true;
      waiting_since_ = std::chrono::steady_clock::now();
      break;
    case ScriptDirective::Background:
      background_ = line.on;
      log_seen_ = doc.log_lines().size();
      doc.background_jobs = line.on;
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
  return true;
}

bool ScriptRunner::run_command(Document& doc, Dialogs& dialogs, const ScriptLine& line) {
  if (interactive_ && line.command.kind != CommandKind::Print) {
    // As if the user had asked: confirmations may open; failures go to the log and the banner.
    dialogs.request(doc, line.command);
    return true;
  }
  const CommandResult res = apply(doc, line.command);
  log_seen_ = doc.log_lines().size();  // the command's own line is printed below
  if (!res.ok) return fail(res.message);
  if (!res.message.empty()) std::fprintf(stderr, "meshsmooth-studio: %s\n", res.message.c_str());
  if (!res.output.empty()) {
    // stdout holds only print's JSON lines; a failed write fails the script (issue 15).
    if (std::printf("%s\n", res.output.c_str()) < 0 || std::fflush(stdout) != 0)
      return fail("cannot write to stdout");
  }
  return true;
}

}  // namespace meshsmooth::studio
