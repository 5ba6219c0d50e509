// Where the Smoother's planar SSO cycles can run besides the CPU: a backend that holds
// the mesh and its positions in memory of its own (the CUDA device, core/cuda/cuda_sso.h) and runs
// whole cycles there. The Smoother keeps the positions in the backend across cycles and copies
// them back only when something on the host reads them (core/smoother/detail/smoother_device.cpp),
// so this interface is the whole of what the Smoother needs from a device; tests implement it on
// the CPU to exercise that plumbing without a GPU (tests/support/cpu_cycle_backend.h).
//
// A backend runs exactly the CPU Smoother's planar cycle: eq. 3-7 with the cycle's parameters and
// the validity guard (from a valid state on, offending nodes pulled back halfway, then fully).
// It has no boundary slide and no untangling node search: the Smoother runs those cycles on the
// CPU (docs/gpu.md).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/planar/sso.h"
#include "core/smoother/smoother.h"

namespace meshsmooth {

/// What a backend cycle does: eq. 3-7's parameters (`cycle.metric` is also the metric of the
/// report's quality figures) and the guard.
struct BackendCycleParams {
  SsoCycleParams cycle;
  GuardOptions guard;
};
/// Every field equal (a change of any of them must reach the backend before the next cycle).
bool operator==(const BackendCycleParams& a, const BackendCycleParams& b);
inline bool operator!=(const BackendCycleParams& a, const BackendCycleParams& b) {
  return !(a == b);
}

/// The backend parameters of the Smoother's cycle under `effective` (effective_options()).
BackendCycleParams backend_cycle_params(const SmoothOptions& effective);

class CycleBackend {
 public:
  virtual ~CycleBackend() = default;
  /// What runs the cycles, for messages and reports ("NVIDIA H100 80GB HBM3").
  virtual std::string name() const = 0;
  /// Empty when cycles with `params` run here; else why not, in one line.
  virtual std::string unsupported(const BackendCycleParams& params) const = 0;
  /// Replaces everything the backend holds: the planar mesh's connectivity (topology built) and
  /// positions (x, y), the movable flags (Smoother::movable()) and the parameters.
  virtual void upload(const Mesh& mesh, const std::vector<uint8_t>& movable,
                      const BackendCycleParams& params) = 0;
  /// New positions (x, y of each node) on the uploaded connectivity.
  virtual void upload_positions(const std::vector<Vec3>& points) = 0;
  virtual void set_movable(const std::vector<uint8_t>& movable) = 0;
  virtual void set_params(const BackendCycleParams& params) = 0;
  /// One cycle on the backend's positions. Fills the CycleReport fields the CPU cycle fills:
  /// guarded, guard_rounds, nodes_reset, max_move, mean_move, and mean_quality, min_quality,
  /// invalid of the positions after the cycle (params.cycle.metric); nodes_untangled is 0.
  virtual CycleReport cycle() = 0;
  /// Writes the backend's positions into x, y of `points` (one per node; z untouched).
  virtual void download_positions(std::vector<Vec3>& points) const = 0;
  /// Keeps a copy of the current positions in the backend (run()'s best state, so that keeping
  /// it costs no transfer), and puts it back.
  virtual void store_checkpoint() = 0;
  virtual void restore_checkpoint() = 0;
  /// Time the backend spent in cycles so far, in milliseconds of its own clock (CUDA events).
  virtual double device_ms() const = 0;
};

/// Whether the CUDA backend can be used: `available` false with the reason in `message` (no
/// device, no driver, built without CUDA); otherwise the device's name in `message`.
struct CudaProbe {
  bool available = false;
  std::string message;
};
CudaProbe probe_cuda();

/// The CUDA backend when this build has one and a device is usable; otherwise null, and
/// *why_not says why in one line ("no CUDA device: ...").
std::unique_ptr<CycleBackend> make_cuda_backend(std::string* why_not);

}  // namespace meshsmooth
