#include "app/studio/recorder.h"

#include <ostream>

#include "app/studio/script.h"
#include "core/io/atomic_file.h"

namespace meshsmooth::studio {

SessionRecorder::SessionRecorder(std::string path) : path_(std::move(path)) {
  write();
}

void SessionRecorder::applied(const Document& doc, const Command& c) {
  switch (c.kind) {
    case CommandKind::Run:
      if (doc.busy()) return;  // a background run: written when adopted (it may be cancelled)
      break;
    case CommandKind::Step:
    case CommandKind::Open:
      if (doc.busy()) return;  // a background job: written when adopted
      if (c.kind == CommandKind::Step) return adopted_cycles(c.n);
      break;
    case CommandKind::TogglePin: {
      Command pin = c;
      pin.kind = doc.mesh().pinned[size_t(c.n)] ? CommandKind::Pin : CommandKind::Unpin;
      return add(*script_text(pin));
    }
    case CommandKind::Play:
    case CommandKind::Pause:
    case CommandKind::TogglePlay:
    case CommandKind::Cancel:
      return;  // their cycles are recorded as they are adopted
    default:
      break;
  }
  if (std::optional<std::string> line = script_text(c)) add(std::move(*line));
}

void SessionRecorder::adopted_cycles(long n) {
  if (n <= 0) return;
  if (pending_steps_ > 0) {
    lines_.pop_back();
    n += pending_steps_;
  }
  add("step " + std::to_string(n));
  pending_steps_ = n;
}

void SessionRecorder::adopted_run(long cycles, bool cancelled, long cycle_limit) {
  const bool cut = cancelled && cycles < cycle_limit;
  if (cut) add("cycles " + std::to_string(cycles));
  add("run");
  if (cut) add("cycles " + std::to_string(cycle_limit));
}

void SessionRecorder::adopted_open(const std::string& path) {
  Command open;
  open.kind = CommandKind::Open;
  open.text = path;
  if (std::optional<std::string> line = script_text(open)) add(std::move(*line));
}

void SessionRecorder::add(std::string line) {
  pending_steps_ = 0;
  lines_.push_back(std::move(line));
  write();
}

void SessionRecorder::write() const {
  write_file_atomically(path_, [&](std::ostream& out) {
    out << "# meshsmooth-studio session (--record); replay: meshsmooth-studio --script FILE\n";
    for (const std::string& l : lines_) out << l << '\n';
  });
}

}  // namespace meshsmooth::studio
