// meshsmooth convert IN OUT: read any supported format, write another (numbering kept).
#include "app/cli/commands.h"
#include "app/cli/progress.h"

namespace ms::cli {
namespace {

struct ConvertArgs {
  std::string in, out;
  bool binary = false, big_endian = false, ascii = false;
  int msh_version = 41;
};

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("convert", "Convert a mesh between formats (by extension)");
  auto args = std::make_shared<ConvertArgs>();
  cmd->add_option("IN", args->in, "input mesh")->required();
  cmd->add_option("OUT", args->out, "output mesh")->required();
  cmd->add_flag("--binary", args->binary, "PLY output: binary little-endian instead of ASCII");
  cmd->add_flag("--big-endian", args->big_endian,
                "PLY output: binary big-endian (the default for a big-endian PLY input)");
  cmd->add_flag("--ascii", args->ascii, "STL output: ASCII instead of binary");
  cmd->add_option("--msh-version", args->msh_version, "Gmsh output: 41 (default) or 22")
      ->check(CLI::IsMember({41, 22}));
  cmd->callback([args] {
    StageProgress progress("convert", {"reading " + args->in, "writing " + args->out});
    ReadReport read;
    Mesh mesh = load_mesh_verbose(args->in, &read);
    progress.begin(1);
    WriteOptions options;
    options.binary = args->binary;
    options.big_endian = args->big_endian || (read.big_endian && !args->binary);
    options.ascii = args->ascii;
    options.msh_version = args->msh_version;
    write_mesh(mesh, args->out, options);
  });
}

RegisterCommand reg(setup);

}  // namespace
}  // namespace ms::cli
