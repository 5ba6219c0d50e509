#include "app/cli/option_flags.h"

#include "core/mesh/error.h"
#include "core/smoother/option_table.h"

namespace meshsmooth::cli {

namespace {

/// "most cycles ([0, 100000]; default 50)", "smoothing method (sso | getme | ...; default sso)".
std::string help_line(const OptionInfo& row) {
  std::string what;
  switch (row.type) {
    case OptionType::Flag:
      break;
    case OptionType::Choice:
      for (const std::string& c : row.choices) what += (what.empty() ? "" : " | ") + c;
      break;
    case OptionType::NodeList:
      what = "comma-separated";
      break;
    case OptionType::Int:
    case OptionType::Real:
    case OptionType::RealList:
      what =
          (row.type == OptionType::RealList ? "comma-separated, each in " : "") + bounds_text(row);
      break;
  }
  const std::string dflt = row.type == OptionType::Flag
                               ? row.default_value
                               : (row.default_value.empty() ? "none" : row.default_value);
  return row.help + " (" + (what.empty() ? "" : what + "; ") + "default " + dflt + ")";
}

}  // namespace

OptionFlags::OptionFlags(CLI::App* cmd) {
  for (const OptionInfo& row : option_table()) {
    auto g = std::make_unique<Given>();
    g->key = row.key;
    g->flag = row.type == OptionType::Flag;
    if (row.type == OptionType::Flag) {
      g->option = cmd->add_flag("--" + row.key + ",!--no-" + row.key, g->on, help_line(row));
    } else {
      g->option = cmd->add_option("--" + row.key, g->text, help_line(row));
      g->option->type_name(row.type == OptionType::Int        ? "INT"
                           : row.type == OptionType::Real     ? "REAL"
                           : row.type == OptionType::Choice   ? "NAME"
                           : row.type == OptionType::NodeList ? "IDS"
                                                              : "REALS");
    }
    given_.push_back(std::move(g));
  }
}

void OptionFlags::apply(SmoothOptions& o) const {
  for (const auto& g : given_) {
    if (g->option->count() == 0) continue;
    const std::string error = set_option(o, g->key, g->flag ? (g->on ? "on" : "off") : g->text);
    if (!error.empty()) throw MeshError("--" + error);
  }
}

}  // namespace meshsmooth::cli
