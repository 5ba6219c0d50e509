// One table of the Smoother's options (core/smoother/options.h): one row per knob, from which the
// CLI's smooth flags, the editor's SetOption command and script words, the report's options block
// and validate() are built. A row's key is the CLI flag without `--`, the editor's script word and
// the report's JSON key: the field's name in kebab case, without a unit suffix (corner-angle is
// boundary.corner_angle_deg), the concern's own name for its switch or mode (guard is
// guard.enabled, boundary is boundary.mode), the concern as a prefix where the field alone would
// be vague (guard-partial-rounds, finish-rounds). A new knob is one field and one row here.
//
// Text forms: flags on / off (also true / false, 1 / 0), integers and reals in C notation (reals
// written as the shortest text that reads back to the same double), a choice by its name, lists
// comma-separated (node ids 0-based). Not in the table: keep_history (the Smoother's memory
// policy, no smoothing knob) and the passes' inner tuning (FinishOptions, PolishOptions fields
// other than the finish pass's node-search, relax and relax-rho).
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/smoother/options.h"

namespace meshsmooth {

enum class OptionType {
  Flag,      ///< on / off; the CLI has --KEY and --no-KEY
  Int,       ///< an integer within [min, max]
  Real,      ///< a finite real within [min, max] ((min, max] with min_exclusive)
  Choice,    ///< one of `choices`
  NodeList,  ///< node ids (0-based); their range is checked against the mesh by the Smoother
  RealList,  ///< reals, each within the bounds as for Real
};

struct OptionInfo {
  std::string key;
  OptionType type = OptionType::Flag;
  std::string help;            ///< one line, for --help and the editor's tooltip
  double min = 0, max = 0;     ///< bounds of Int, Real and RealList values (inclusive)
  bool min_exclusive = false;  ///< the lower bound itself is refused
  /// The span an editor slider covers (within [min, max]; typing a value may use all of it):
  /// the values in use, not every value the engine accepts (stretch: [0, 4] of [0, 100]).
  double slider_min = 0, slider_max = 0;
  std::vector<std::string> choices;  ///< a Choice's values
  /// A change takes effect only through Smoother::refresh_constraints() (which nodes may move:
  /// pins, boundary, feature lines); Smoother::set_options() calls it then.
  bool rebuilds_constraints = false;
  std::string default_value;  ///< the text form in a default-constructed SmoothOptions
  /// The text form of the row's value in `o`.
  std::function<std::string(const SmoothOptions& o)> get;
  /// Parses `value` into `o`: "" when done, else the error (set_option's), `o` unchanged.
  std::function<std::string(SmoothOptions& o, std::string_view value)> set;
};

/// Every row, in the order of --help and the report's options block.
const std::vector<OptionInfo>& option_table();
/// The row of `key`, or null.
const OptionInfo* find_option(std::string_view key);
/// Sets option `key` from its text form: "" when done, else one line naming the option and what
/// it accepts ("cycles: -3 is outside [0, 100000]"); `o` is unchanged then. NaN and infinities are
/// always refused.
std::string set_option(SmoothOptions& o, std::string_view key, std::string_view value);
/// The text form of option `key` in `o` (empty for an unknown key).
std::string option_value(const SmoothOptions& o, std::string_view key);
/// The bounds of a numeric row as the messages write them: "[0, 100000]", "(0, 1]".
std::string bounds_text(const OptionInfo& row);
/// "" when every row's value in `o` is within its bounds, else the first error, as set_option's.
std::string validate(const SmoothOptions& o);
/// Whether going from `from` to `to` changes a row that rebuilds the constraints.
bool constraints_change(const SmoothOptions& from, const SmoothOptions& to);

}  // namespace meshsmooth
