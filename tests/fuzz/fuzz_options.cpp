// libFuzzer target for the command line's option parser: the smooth subcommand's flags (one per
// option-table row, and the output flags) parsed by CLI11 from the input's lines as words, then
// applied as `meshsmooth smooth` applies them. Nothing is read or smoothed. Anything but a clean
// CLI11 parse error or MeshError is a bug, and so is an accepted value that validate() refuses
// or that does not read back to itself (NaN, an infinity or an out-of-range value let through).
// fuzz-sources: app/cli/option_flags.cpp app/cli/output_flags.cpp
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/cli/option_flags.h"
#include "app/cli/output_flags.h"
#include "core/mesh/error.h"
#include "core/smoother/option_table.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> words = {"smooth"};
  std::string word;
  for (size_t i = 0; i <= size && words.size() < 64; ++i) {
    if (i < size && data[i] != '\n') {
      word += char(data[i]);
      continue;
    }
    words.push_back(word);
    word.clear();
  }
  std::reverse(words.begin(), words.end());  // CLI11 takes the words last first

  CLI::App app{"fuzz"};
  auto* cmd = app.add_subcommand("smooth");
  std::string in, out;
  cmd->add_option("IN", in);
  cmd->add_option("-o,--output", out);
  meshsmooth::cli::OptionFlags flags(cmd);
  meshsmooth::cli::OutputFlags output(cmd);
  try {
    app.parse(words);
  } catch (const CLI::ParseError&) {
    return 0;
  }
  meshsmooth::SmoothOptions o;
  try {
    flags.apply(o);
  } catch (const meshsmooth::MeshError&) {
    return 0;
  }
  if (!meshsmooth::validate(o).empty()) std::abort();
  // Every value reads back to itself through its text form.
  for (const meshsmooth::OptionInfo& row : meshsmooth::option_table()) {
    meshsmooth::SmoothOptions again;
    if (!meshsmooth::set_option(again, row.key, row.get(o)).empty()) std::abort();
    if (row.get(again) != row.get(o)) std::abort();
  }
  try {
    output.check(out.empty() ? std::string("out.obj") : out);
  } catch (const meshsmooth::MeshError&) {
    return 0;
  }
  meshsmooth::WriteOptions written;
  output.apply(meshsmooth::ReadReport{}, written);
  return 0;
}
