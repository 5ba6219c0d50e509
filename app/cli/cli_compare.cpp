// meshsmooth compare ORIGINAL RESULT [--json] [--spacing F]: how far apart two surfaces are. The
// two-sided Hausdorff distance, mean and RMS distance, by dense sampling of both surfaces and exact
// point-to-triangle distances (core/surface/surface_distance.h), each absolute and divided by the
// original's mean edge length (the paper's "geometric error", Table 3). Schema of --json:
// docs/results-surface.md.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/commands.h"
#include "core/surface/surface_distance.h"

namespace meshsmooth::cli {
namespace {

struct CompareArgs {
  std::string original, result;
  bool json = false;
  double spacing = SurfaceDistanceOptions{}.spacing_fraction;
};

nlohmann::json side_json(const OneSidedDistance& s) {
  return {
      {"max", s.max}, {"mean", s.mean}, {"rms", s.rms}, {"area", s.area}, {"samples", s.samples}};
}

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare", "Distances between two surfaces: Hausdorff, mean, RMS (absolute and relative)");
  auto args = std::make_shared<CompareArgs>();
  cmd->add_option("ORIGINAL", args->original, "the reference mesh (its mean edge length scales)")
      ->required();
  cmd->add_option("RESULT", args->result, "the mesh to measure against it")->required();
  cmd->add_flag("--json", args->json, "print the distances as JSON");
  cmd->add_option("--spacing", args->spacing,
                  "sample spacing, fraction of the original mean edge length (default 0.05)")
      ->check(CLI::Range(1e-4, 10.0));
  cmd->callback([args] {
    const Mesh original = load_mesh_verbose(args->original);
    Mesh result = load_mesh_verbose(args->result);
    // A planar mesh off the xy plane is held in its plane's frame, centred on its own nodes:
    // the result is measured in the original's frame.
    move_to_frame(result, original.plane);
    SurfaceDistanceOptions options;
    options.spacing_fraction = args->spacing;
    const SurfaceDistance d = surface_distance(original, result, options);
    if (args->json) {
      nlohmann::json j = {
          {"original", args->original},
          {"result", args->result},
          {"reference_length", d.reference_length},
          {"spacing", d.spacing},
          {"hausdorff", {{"absolute", d.hausdorff}, {"relative", d.hausdorff_relative}}},
          {"mean", {{"absolute", d.mean}, {"relative", d.mean_relative}}},
          {"rms", {{"absolute", d.rms}, {"relative", d.rms_relative}}},
          {"original_to_result", side_json(d.original_to_result)},
          {"result_to_original", side_json(d.result_to_original)}};
      std::cout << j.dump(2) << "\n";
      return;
    }
    char buf[1024];
    std::string out;
    std::snprintf(buf, sizeof buf, "%s vs %s: %zu / %zu nodes, %zu / %zu elements\n",
                  args->original.c_str(), args->result.c_str(), original.num_nodes(),
                  result.num_nodes(), original.num_elements(), result.num_elements());
    out += buf;
    std::snprintf(buf, sizeof buf,
                  "  original mean edge length %.6g; samples every %.4g (maxima exact to within "
                  "that)\n\n  %-10s %14s %14s\n",
                  d.reference_length, d.spacing, "", "absolute", "/ mean edge");
    out += buf;
    const std::pair<const char*, std::pair<double, double>> rows[] = {
        {"hausdorff", {d.hausdorff, d.hausdorff_relative}},
        {"mean", {d.mean, d.mean_relative}},
        {"rms", {d.rms, d.rms_relative}}};
    for (const auto& [name, v] : rows) {
      std::snprintf(buf, sizeof buf, "  %-10s %14.6g %14.6g\n", name, v.first, v.second);
      out += buf;
    }
    for (const auto& [name, s] : {std::pair<const char*, const OneSidedDistance&>{
                                      "original -> result", d.original_to_result},
                                  {"result -> original", d.result_to_original}}) {
      std::snprintf(buf, sizeof buf, "\n  %s: max %.6g, mean %.6g, rms %.6g (%zu samples)", name,
                    s.max, s.mean, s.rms, s.samples);
      out += buf;
    }
    std::cout << out << "\n";
  });
}

RegisterCommand reg(setup);

}  // namespace
}  // namespace meshsmooth::cli
