// The smooth subcommand's option flags, one per row of the option table
// (core/smoother/option_table.h): --KEY VALUE, and --KEY / --no-KEY for a flag. The help line of
// each is the row's help, its bounds or choices and its default.
#pragma once
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "core/smoother/options.h"

namespace meshsmooth::cli {

class OptionFlags {
 public:
  /// Adds every row's flag to `cmd`; the values given land here when `cmd` parses.
  explicit OptionFlags(CLI::App* cmd);
  /// Writes the values given on the command line into `o`, in table order. Throws MeshError
  /// "--KEY: ..." (set_option's message) for a value the row refuses.
  void apply(SmoothOptions& o) const;

 private:
  struct Given {
    std::string key;
    CLI::Option* option = nullptr;  ///< count() > 0 once given
    bool flag = false;              ///< a Flag row: --KEY / --no-KEY
    std::string text;               ///< the value given (not a flag)
    bool on = false;                ///< a flag's value given
  };
  std::vector<std::unique_ptr<Given>> given_;  ///< stable addresses: CLI11 writes into them
};

}  // namespace meshsmooth::cli
