// meshsmooth: the command-line tool. Exit codes: 0 success, 2 bad input (the message names the
// file and line or element), 1 internal error.

#include <csignal>
#include <cstdio>
#include <iostream>

#include "app/cli/commands.h"
#include "core/io/atomic_file.h"
#include "core/mesh/error.h"

namespace meshsmooth::cli {

std::vector<CommandSetup>& command_registry() {
  static std::vector<CommandSetup> registry;
  return registry;
}

Mesh load_mesh_verbose(const std::string& path, ReadReport* report) {
  ReadReport local;
  ReadReport& r = report ? *report : local;
  Mesh mesh = read_mesh(path, &r);
  for (const std::string& m : r.messages) std::cerr << "meshsmooth: " << m << "\n";
  return mesh;
}

/// A CLI11 parse error as one "meshsmooth: ..." line: an unknown command is named as such (CLI11
/// says only that a subcommand is required), and the rest point to the help of what was parsed.
std::string parse_error_line(CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  std::string commands;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    commands += (commands.empty() ? "" : ", ") + sub->get_name();
  if (app.get_subcommands().empty()) {
    if (argc < 2) return "no command given (commands: " + commands + "; meshsmooth --help)";
    if (argv[1][0] != '-')
      return "unknown command '" + std::string(argv[1]) + "' (commands: " + commands + ")";
    return "unknown option '" + std::string(argv[1]) + "' before a command (commands: " + commands +
           "; meshsmooth --help)";
  }
  std::string help = "meshsmooth --help";
  if (!app.get_subcommands().empty())
    help = "meshsmooth " + app.get_subcommands().front()->get_name() + " --help";
  return std::string(e.what()) + " (" + help + ")";
}

// An interrupted write leaves no temporary file behind; then the signal ends the process as it
// would have.
void on_interrupt(int sig) {
  remove_pending_temporary();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace meshsmooth::cli

int main(int argc, char** argv) {
  std::signal(SIGINT, meshsmooth::cli::on_interrupt);
  std::signal(SIGTERM, meshsmooth::cli::on_interrupt);
  CLI::App app{"meshsmooth: mesh quality statistics and SSO smoothing"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "meshsmooth 0.1.0");
  for (meshsmooth::cli::CommandSetup setup : meshsmooth::cli::command_registry()) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "meshsmooth: " << meshsmooth::cli::parse_error_line(app, e, argc, argv) << "\n";
    return 2;
  } catch (const meshsmooth::MeshError& e) {
    std::cerr << "meshsmooth: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "meshsmooth: internal error: " << e.what() << "\n";
    return 1;
  }
  // What went to standard output (stats --json, --report -) must have arrived: a full disk or a
  // closed pipe is an error, not a success.
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << "meshsmooth: writing to standard output failed\n";
    return 1;
  }
  return 0;
}
