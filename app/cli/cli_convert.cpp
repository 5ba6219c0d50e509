// meshsmooth convert IN OUT: read any supported format, write another (numbering kept).
#include "app/cli/commands.h"
#include "app/cli/output_flags.h"
#include "app/cli/progress.h"
#include "app/cli/volume_commands.h"
#include "core/mesh/error.h"

namespace meshsmooth::cli {
namespace {

struct ConvertArgs {
  std::string in, out;
};

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("convert", "Convert a mesh between formats (by extension)");
  auto args = std::make_shared<ConvertArgs>();
  cmd->add_option("IN", args->in, "input mesh")->required();
  cmd->add_option("OUT", args->out, "output mesh")->required();
  auto output = std::make_shared<OutputFlags>(cmd);
  cmd->callback([args, output] {
    check_output_path(args->out);  // before the read: a bad output name fails at once
    output->check(args->out);
    ReadReport read;
    Mesh mesh;
    try {
      StageProgress reading("convert", {"reading " + args->in});
      mesh = load_mesh_verbose(args->in, &read);
    } catch (const VolumeMeshError&) {
      return volume_convert(args->in, args->out, output->volume_msh_version());
    }
    StageProgress progress("convert", {"writing " + args->out});
    WriteOptions options;
    output->apply(read, options);
    write_mesh(mesh, args->out, options);
  });
}

RegisterCommand reg(setup);

}  // namespace
}  // namespace meshsmooth::cli
