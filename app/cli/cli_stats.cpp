// meshsmooth stats FILE [--metric M] [--bins N] [--worst K] [--json]: quality statistics of a mesh,
// as a small table with an ASCII histogram, or as JSON (schema in docs/cli-stats.md).
#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <iostream>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/json_report.h"
#include "app/cli/progress.h"
#include "app/cli/volume_commands.h"
#include "core/mesh/error.h"
#include "core/quality/quality.h"
#include "core/quality/stats.h"

namespace meshsmooth::cli {
namespace {

struct StatsArgs {
  std::string file;
  std::string metric = "auto";
  int bins = StatsOptions{}.bins;
  size_t worst = StatsOptions{}.worst;
  bool json = false;
};

// "triangles" / "triangle", ..., "12-gons" / "12-gon".
std::string size_name(int n, bool plural) {
  static const char* const names[] = {"triangle", "quad",     "pentagon",
                                      "hexagon",  "heptagon", "octagon"};
  std::string name = n >= 3 && n <= 8 ? names[n - 3] : std::to_string(n) + "-gon";
  return plural ? name + "s" : name;
}

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char buf[256];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

std::string summary_row(const std::string& label, const QualitySummary& s) {
  return format("  %-10s %9zu  %8.4f  %8.4f  %8.4f  %8zu\n", label.c_str(), s.count, s.mean, s.min,
                s.max, s.invalid);
}

void print_table(const QualityStats& stats, const Mesh& mesh, const StatsArgs& args,
                 const std::vector<double>& quality) {
  std::string out;
  out += args.file +
         format(": %zu nodes, %zu elements, metric ", mesh.num_nodes(), mesh.num_elements()) +
         args.metric + "\n\n";
  out += format("  %-10s %9s  %8s  %8s  %8s  %8s\n", "elements", "count", "mean", "min", "max",
                "invalid");
  for (const auto& [size, s] : stats.by_size) out += summary_row(size_name(size, true), s);
  if (stats.by_size.size() > 1) out += summary_row("all", stats.total);

  // Histogram of all elements: one row per bin, bars scaled to the fullest bin (40 characters);
  // any non-empty bin shows at least one '#'.
  out += "\n  quality histogram (all elements)\n";
  const size_t fullest = std::max<size_t>(
      1, *std::max_element(stats.total.histogram.begin(), stats.total.histogram.end()));
  const size_t bins = stats.total.histogram.size();
  for (size_t b = 0; b < bins; ++b) {
    size_t c = stats.total.histogram[b];
    size_t bar = c ? std::max<size_t>(1, c * 40 / fullest) : 0;
    out += format("  [%.3f, %.3f%c %9zu", stats.edges[b], stats.edges[b + 1],
                  b + 1 == bins ? ']' : ')', c);
    out += bar ? "  " + std::string(bar, '#') + "\n" : "\n";
  }
  out += format("  invalid (<= 0) %9zu\n", stats.total.invalid);

  if (!stats.total.worst.empty()) {
    out += "\n  worst elements (lowest quality first; 0-based index in file order)\n";
    for (uint32_t e : stats.total.worst) {
      // The file's own element id (Gmsh tags), in a column of its own when the format has them.
      std::string tag;
      if (mesh.elem_tags.size() == mesh.num_elements())
        tag = format("  %-16s",
                     ("tag " + std::to_string(static_cast<long long>(mesh.elem_tags[e]))).c_str());
      out += format("  element %9u%s  %-9s  %8.4f\n", e, tag.c_str(),
                    size_name(mesh.element_size(e), false).c_str(), quality[e]);
    }
  }
  std::cout << out;
}

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("stats", "Quality statistics of a mesh");
  auto args = std::make_shared<StatsArgs>();
  cmd->add_option("FILE", args->file, "input mesh")->required();
  cmd->add_option("--metric", args->metric,
                  "quality metric: auto (default: radius-ratio for triangles, mean-ratio "
                  "otherwise), radius-ratio, mean-ratio, scaled-jacobian, min-angle")
      ->check([](const std::string& name) -> std::string {
        if (parse_metric(name)) return "";
        return "unknown metric '" + name +
               "' (expected auto, radius-ratio, mean-ratio, scaled-jacobian or min-angle)";
      });
  cmd->add_option("--bins", args->bins, "histogram bins over [0, 1] (default 20)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--worst", args->worst, "how many of the worst elements to list (default 10)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_flag("--json", args->json, "print the statistics as JSON (schema: docs/cli-stats.md)");
  cmd->callback([args] {
    const Metric metric = *parse_metric(args->metric);
    StatsOptions options;
    options.bins = args->bins;
    options.worst = args->worst;
    Mesh mesh;
    std::vector<double> quality;
    QualityStats stats;
    {  // the progress line ends before the table starts
      StageProgress progress("stats", {"reading " + args->file, "measuring quality"});
      try {
        mesh = load_mesh_verbose(args->file);
      } catch (const VolumeMeshError&) {
        return volume_stats(args->file, args->json);
      }
      progress.begin(1);
      quality = element_qualities(mesh, metric);
      stats = quality_stats(mesh, quality, options);
    }
    if (args->json)
      std::cout << stats_to_json(stats, mesh, metric).dump(2) << "\n";
    else
      print_table(stats, mesh, *args, quality);
  });
}

RegisterCommand reg(setup);

}  // namespace
}  // namespace meshsmooth::cli
