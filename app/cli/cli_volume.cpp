// The volume branch of the subcommands (app/cli/volume_commands.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "app/cli/json_report.h"
#include "app/cli/progress.h"
#include "app/cli/volume_commands.h"
#include "core/mesh/error.h"
#include "core/volume/smooth_volume.h"
#include "generate/generate_volume.h"

namespace meshsmooth::cli {

namespace {

constexpr VolumeMetric kVolumeMetrics[] = {VolumeMetric::MeanRatio, VolumeMetric::ScaledJacobian,
                                           VolumeMetric::RadiusRatio};

struct TypeSummary {
  size_t count = 0, invalid = 0;
  double sum = 0, min = 1, max = -1;
};

// Per cell type (and "all") under one metric, summed in cell order.
std::map<std::string, TypeSummary> summaries(const VolumeMesh& mesh, VolumeMetric metric) {
  std::map<std::string, TypeSummary> by_type;
  for (size_t c = 0; c < mesh.num_cells(); ++c) {
    const double q = cell_quality(mesh, c, metric);
    for (const char* key : {cell_type_name(mesh.cell_types[c]), "all"}) {
      TypeSummary& s = by_type[key];
      ++s.count;
      s.sum += q;
      s.min = std::min(s.min, q);
      s.max = std::max(s.max, q);
      s.invalid += q <= 0;
    }
  }
  return by_type;
}

nlohmann::json summary_json(const VolumeQualitySummary& s) {
  return {{"mean", s.mean}, {"min", s.min}, {"invalid", s.invalid}};
}

}  // namespace

VolumeMesh load_volume_verbose(const std::string& path, VolumeReadReport* report) {
  VolumeReadReport local;
  VolumeReadReport& r = report ? *report : local;
  VolumeMesh mesh = read_volume_mesh(path, &r);
  for (const std::string& m : r.messages) std::cerr << "meshsmooth: " << m << "\n";
  return mesh;
}

void volume_stats(const std::string& file, bool json) {
  const VolumeMesh mesh = load_volume_verbose(file);
  if (json) {
    nlohmann::json j = {{"file", file},
                        {"volume", true},
                        {"nodes", mesh.num_nodes()},
                        {"cells", mesh.num_cells()},
                        {"boundary_faces", mesh.num_boundary_faces()}};
    for (VolumeMetric m : kVolumeMetrics)
      for (const auto& [type, s] : summaries(mesh, m))
        j["metrics"][volume_metric_name(m)][type] = {{"count", s.count},
                                                     {"mean", s.sum / double(s.count)},
                                                     {"min", s.min},
                                                     {"max", s.max},
                                                     {"invalid", s.invalid}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  char line[160];
  std::string out = file + ": " + std::to_string(mesh.num_nodes()) + " nodes, " +
                    std::to_string(mesh.num_cells()) + " cells, " +
                    std::to_string(mesh.num_boundary_faces()) + " boundary faces\n";
  for (VolumeMetric m : kVolumeMetrics) {
    std::snprintf(line, sizeof line, "\n  %-16s %9s  %8s  %8s  %8s  %8s\n", volume_metric_name(m),
                  "count", "mean", "min", "max", "invalid");
    out += line;
    for (const auto& [type, s] : summaries(mesh, m)) {
      std::snprintf(line, sizeof line, "  %-16s %9zu  %8.4f  %8.4f  %8.4f  %8zu\n", type.c_str(),
                    s.count, s.sum / double(s.count), s.min, s.max, s.invalid);
      out += line;
    }
  }
  out += "\n  radius-ratio is for tetrahedra; other cells are scored by their mean ratio there\n";
  std::cout << out;
}

void volume_convert(const std::string& in, const std::string& out, int msh_version) {
  check_volume_output_path(out);
  StageProgress progress("convert", {"reading " + in, "writing " + out});
  VolumeReadReport read;
  const VolumeMesh mesh = load_volume_verbose(in, &read);
  progress.begin(1);
  VolumeWriteOptions options;
  options.msh_version = msh_version ? msh_version : read.msh_version ? read.msh_version : 41;
  write_volume_mesh(mesh, out, options);
}

nlohmann::json volume_smooth(const std::string& in, const std::string& out, const SmoothOptions& o,
                             int threads, int msh_version) {
  if (o.boundary.mode == BoundaryMode::Slide || !o.boundary.slide_edges.empty())
    throw MeshError(
        "--boundary slide: volume meshes keep their boundary nodes fixed (sliding on "
        "the boundary surface is not implemented for volumes)");
  VolumeSmoothOptions v;
  switch (o.method) {
    case SmoothMethod::Sso:
      v.method = VolumeMethod::Sso;
      break;
    case SmoothMethod::Laplace:
      v.method = VolumeMethod::Laplace;
      break;
    case SmoothMethod::SmartLaplace:
      v.method = VolumeMethod::SmartLaplace;
      break;
    case SmoothMethod::Getme:
      v.method = VolumeMethod::Getme;
      break;
  }
  v.cycles = o.stop.cycles;
  if (o.sso.stretch > 0) v.sso.stretch = o.sso.stretch;
  v.sso.threads = threads;
  check_volume_output_path(out);
  VolumeReadReport read;
  VolumeMesh mesh = load_volume_verbose(in, &read);
  for (uint32_t id : o.boundary.pins)
    if (id >= mesh.num_nodes())
      throw MeshError("--pins: node " + std::to_string(id) + " out of range (mesh has " +
                      std::to_string(mesh.num_nodes()) + " nodes)");
  v.pins = o.boundary.pins;
  Progress progress("smooth", uint64_t(v.cycles));
  char detail[96];
  const VolumeSmoothReport rep = smooth_volume(mesh, v, [&](const VolumeCycleReport& c) {
    std::snprintf(detail, sizeof detail, "mean %.4f min %.4f invalid %zu", c.quality.mean,
                  c.quality.min, c.quality.invalid);
    progress.update(uint64_t(std::min(c.cycle, v.cycles)), detail);
  });
  progress.finish();
  VolumeWriteOptions wo;
  wo.msh_version = msh_version ? msh_version : read.msh_version ? read.msh_version : 41;
  wo.quality_name = volume_metric_name(v.sso.metric);
  for (size_t c = 0; c < mesh.num_cells(); ++c)
    wo.cell_quality.push_back(cell_quality(mesh, c, v.sso.metric));
  write_volume_mesh(mesh, out, wo);
  nlohmann::json j = {{"input", in},
                      {"output", out},
                      {"volume", true},
                      {"method", volume_method_name(v.method)},
                      {"metric", volume_metric_name(v.sso.metric)},
                      {"before", summary_json(rep.before)},
                      {"after", summary_json(rep.after)}};
  j["cycles"] = nlohmann::json::array();
  for (const VolumeCycleReport& c : rep.cycles) {
    nlohmann::json entry = summary_json(c.quality);
    entry["cycle"] = c.cycle;
    entry["nodes_reset"] = c.nodes_reset;
    j["cycles"].push_back(entry);
  }
  std::fprintf(stderr,
               "meshsmooth: smooth (volume, %s): mean %.4f -> %.4f, min %.4f -> %.4f, invalid "
               "%zu -> %zu, %zu cycles, %s\n",
               volume_method_name(v.method), rep.before.mean, rep.after.mean, rep.before.min,
               rep.after.min, rep.before.invalid, rep.after.invalid, rep.cycles.size(),
               out.c_str());
  return j;
}

void volume_generate(const std::string& kind, const std::string& out, uint64_t seed, size_t size,
                     std::optional<double> distortion) {
  check_volume_output_path(out);
  VolumeGridOptions o;
  o.kind = *parse_volume_grid_kind(kind);
  o.seed = seed;
  // Cells per grid cube: 6 tetrahedra, 1 hexahedron, or on average 4 (2 prisms below, 6
  // tetrahedra above).
  const double per_cube = o.kind == VolumeGridKind::Hexahedra  ? 1.0
                          : o.kind == VolumeGridKind::PrismTet ? 4.0
                                                               : 6.0;
  if (size > 0)
    o.nx = o.ny = o.nz = std::max(1, int(std::lround(std::cbrt(double(size) / per_cube))));
  if (distortion) {
    if (!(*distortion >= 0 && *distortion <= 0.5))
      throw MeshError("--distortion: " + std::to_string(*distortion) +
                      " is outside [0, 0.5] (a fraction of the cube side)");
    o.jitter = *distortion;
  }
  const VolumeMesh mesh = generate_volume_grid(o);
  write_volume_mesh(mesh, out);
  const VolumeQualitySummary q = summarize_volume_quality(mesh, VolumeMetric::MeanRatio);
  std::fprintf(stderr,
               "meshsmooth: %s seed %llu: %zu nodes, %zu cells, mean ratio mean %.4f min %.4f, "
               "%zu invalid -> %s\n",
               kind.c_str(), static_cast<unsigned long long>(seed), mesh.num_nodes(),
               mesh.num_cells(), q.mean, q.min, q.invalid, out.c_str());
}

}  // namespace meshsmooth::cli
