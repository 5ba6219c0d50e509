#include "core/volume/smooth_volume.h"

#include <stdexcept>

#include "core/volume/getme_volume.h"
#include "core/volume/laplace_volume.h"

namespace meshsmooth {

const char* volume_method_name(VolumeMethod m) {
  switch (m) {
    case VolumeMethod::Sso:
      return "sso";
    case VolumeMethod::Laplace:
      return "laplace";
    case VolumeMethod::SmartLaplace:
      return "smart-laplace";
    case VolumeMethod::Getme:
      return "getme";
  }
  return "?";
}

std::optional<VolumeMethod> parse_volume_method(const std::string& name) {
  for (VolumeMethod m :
       {VolumeMethod::Sso, VolumeMethod::Laplace, VolumeMethod::SmartLaplace, VolumeMethod::Getme})
    if (name == volume_method_name(m)) return m;
  return std::nullopt;
}

VolumeSmoothReport smooth_volume(VolumeMesh& mesh, const VolumeSmoothOptions& options,
                                 const std::function<void(const VolumeCycleReport&)>& on_cycle) {
  if (options.cycles < 0) throw std::invalid_argument("cycles must be >= 0");
  std::vector<uint8_t> movable(mesh.num_nodes());
  for (size_t i = 0; i < mesh.num_nodes(); ++i) movable[i] = !mesh.is_fixed(i);
  for (uint32_t id : options.pins) {
    if (id >= mesh.num_nodes())
      throw std::invalid_argument("pin " + std::to_string(id) + " out of range (" +
                                  std::to_string(mesh.num_nodes()) + " nodes)");
    movable[id] = 0;
  }
  const VolumeMetric metric = options.sso.metric;
  VolumeSmoothReport report;
  report.before = summarize_volume_quality(mesh, metric);
  VolumeGetmeParams getme;
  getme.metric = metric;
  getme.threads = options.sso.threads;
  getme.guard_partial_rounds = options.sso.guard_partial_rounds;
  const VolumeNeighbours neighbours =
      options.method == VolumeMethod::Laplace || options.method == VolumeMethod::SmartLaplace
          ? build_volume_neighbours(mesh)
          : VolumeNeighbours{};
  std::vector<Vec3> next;
  VolumeSsoBuffers buffers;
  auto record = [&](int cycle, size_t reset) {
    VolumeCycleReport r;
    r.cycle = cycle;
    r.quality = summarize_volume_quality(mesh, metric);
    r.nodes_reset = reset;
    report.cycles.push_back(r);
    if (on_cycle) on_cycle(r);
  };
  for (int cycle = 1; cycle <= options.cycles; ++cycle) {
    size_t reset = 0;
    switch (options.method) {
      case VolumeMethod::Sso:
        reset =
            sso_volume_cycle(mesh, options.sso, movable, mesh.points, buffers, next).nodes_reset;
        mesh.points.swap(next);
        break;
      case VolumeMethod::Laplace:
        laplace_volume_cycle(mesh, neighbours, movable, mesh.points, next, options.sso.threads);
        mesh.points.swap(next);
        break;
      case VolumeMethod::SmartLaplace:
        smart_laplace_volume_cycle(mesh, neighbours, movable, metric, mesh.points);
        break;
      case VolumeMethod::Getme:
        reset = getme_volume_cycle(mesh, getme, movable, mesh.points, buffers, next).nodes_reset;
        mesh.points.swap(next);
        break;
    }
    record(cycle, reset);
  }
  if (options.method == VolumeMethod::Getme)
    for (int pass = 0; pass < getme.sequential_passes; ++pass) {
      getme_volume_sequential_pass(mesh, getme, movable, mesh.points);
      record(options.cycles + pass + 1, 0);
    }
  report.after = summarize_volume_quality(mesh, metric);
  return report;
}

}  // namespace meshsmooth
