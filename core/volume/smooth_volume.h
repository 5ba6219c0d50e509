// A whole volume smoothing run: the chosen method's cycles from the mesh's positions, nodes on
// the boundary surface and pinned nodes fixed, with the mean and minimum quality after each
// cycle. What `meshsmooth smooth` runs on a volume mesh.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/volume/sso_volume.h"

namespace meshsmooth {

enum class VolumeMethod {
  Sso,           ///< the 3-D SSO cycle with its validity guard (sso_volume.h)
  Laplace,       ///< plain Laplacian, no guard (laplace_volume.h)
  SmartLaplace,  ///< smart Laplacian (laplace_volume.h)
  Getme,         ///< GETMe simultaneous then sequential (getme_volume.h)
};

const char* volume_method_name(VolumeMethod m);  ///< "sso", "laplace", "smart-laplace", "getme"
std::optional<VolumeMethod> parse_volume_method(const std::string& name);

struct VolumeSmoothOptions {
  VolumeMethod method = VolumeMethod::Sso;
  int cycles = 50;      ///< cycles run (GETMe: simultaneous cycles; its sequential pass after)
  VolumeSsoParams sso;  ///< SSO parameters; metric and threads serve every method
  std::vector<uint32_t> pins;  ///< nodes kept fixed besides the boundary and mesh.pinned
};

struct VolumeCycleReport {
  int cycle = 0;
  VolumeQualitySummary quality;  ///< after the cycle, under options.sso.metric
  size_t nodes_reset = 0;        ///< SSO and GETMe: nodes the guard pulled back
};

struct VolumeSmoothReport {
  VolumeQualitySummary before, after;
  std::vector<VolumeCycleReport> cycles;
};

/// Runs the cycles on mesh.points in place. `on_cycle`, when set, sees each cycle's report.
/// Throws std::invalid_argument for a pin out of range or cycles < 0. Bit-identical for any
/// options.sso.threads.
VolumeSmoothReport smooth_volume(
    VolumeMesh& mesh, const VolumeSmoothOptions& options,
    const std::function<void(const VolumeCycleReport&)>& on_cycle = {});

}  // namespace meshsmooth
