// Subcommands of the `meshsmooth` tool. Each cli_*.cpp registers itself with a static
// RegisterCommand, so adding a command never touches main.cpp.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "core/io/io.h"

namespace meshsmooth::cli {

using CommandSetup = void (*)(CLI::App& app);

std::vector<CommandSetup>& command_registry();

struct RegisterCommand {
  explicit RegisterCommand(CommandSetup setup) { command_registry().push_back(setup); }
};

/// Reads a mesh, printing every warning of the read to stderr as "meshsmooth: ...".
Mesh load_mesh_verbose(const std::string& path, ReadReport* report = nullptr);

}  // namespace meshsmooth::cli
