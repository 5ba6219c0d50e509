// A progress line on stderr for long work (`smooth`, `generate`): shown only when stderr is a
// terminal and only once the work has taken over about a second, redrawn in place with carriage
// returns, ended with a newline. Nothing at all is printed otherwise, so pipes, logs and tests
// see clean output.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace meshsmooth::cli {

struct ProgressOptions {
  double delay_s = 1.0;     ///< print nothing until the work has run this long
  double interval_s = 0.1;  ///< redraw at most this often
};

class Progress {
 public:
  using Clock = std::function<double()>;  ///< monotonic time in seconds

  /// Reports on stderr when stderr is a terminal; silent otherwise. `total` = 0: unknown.
  Progress(std::string label, uint64_t total, ProgressOptions options = {});
  /// Reports on `out` when `enabled`, timed by `clock` (tests use a fake clock and a string).
  Progress(std::string label, uint64_t total, ProgressOptions options, std::ostream& out,
           bool enabled, Clock clock);
  ~Progress();  ///< finish()
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// `done` units of `total` are finished; `detail` is appended to the line (say, the current
  /// quality). Cheap when nothing is due to be drawn: one clock read.
  void update(uint64_t done, const std::string& detail = {});
  /// Draws the final state and ends the line, if a line was ever drawn. Idempotent.
  void finish();

 private:
  void draw(double now);

  std::string label_;
  uint64_t total_;
  ProgressOptions options_;
  std::ostream* out_;
  bool enabled_;
  Clock clock_;
  double start_;
  double last_draw_ = -1;  ///< time of the last redraw; < 0 before the first
  uint64_t done_ = 0;
  std::string detail_;
  size_t last_width_ = 0;  ///< length of the line drawn last, to blank out its leftovers
  bool finished_ = false;
};

/// Progress through a few long steps that report nothing while they run (reading a file,
/// generating a mesh, writing it): a ticker thread redraws "label: 50% (1/2)  3.2 s  writing X"
/// while a step runs, so a long read is visible as it happens. Same rules as Progress: terminal
/// only, silent for work under a second.
class StageProgress {
 public:
  StageProgress(std::string label, std::vector<std::string> stages);
  /// Reports on `out` when `enabled` (tests), with its own options.
  StageProgress(std::string label, std::vector<std::string> stages, ProgressOptions options,
                std::ostream& out, bool enabled);
  ~StageProgress();  ///< stops the ticker and ends the line
  StageProgress(const StageProgress&) = delete;
  StageProgress& operator=(const StageProgress&) = delete;
  /// Begins stage `index` (0-based) of the list given to the constructor; `detail` follows the
  /// stage's name on the line ("smoothing: cycle 3 of 50").
  void begin(size_t index, const std::string& detail = {});
  /// Replaces the current stage's detail; drawn when the line is next due. Cheap: one clock read.
  void detail(const std::string& detail);

 private:
  void tick();
  std::string current_text() const;  ///< the current stage's name and detail (mutex held)

  Progress progress_;
  std::vector<std::string> stages_;
  std::mutex mutex_;
  std::condition_variable wake_;
  size_t current_ = 0;
  std::string detail_;
  bool stop_ = false;
  std::thread ticker_;
};

}  // namespace meshsmooth::cli
