// The device SSO cycle method (smoother_device.h; docs/gpu.md).
//
// Positions stay on the device across cycles. The Smoother's mesh.points is the host's copy: after
// a device cycle it is stale (host_stale_), and sync_host() downloads it the first time anything on
// the host reads it: mesh(), a history snapshot (keep_history), the finish pass and the polish,
// explain_worst(), qualities(), a CPU cycle, the end of run(). Whatever moves the nodes on the host
// makes the device's copy stale: positions_changed() (set_positions, reset, jump_to, finish,
// polish, run()'s best state) and host_takes_positions() (before a CPU cycle); the next device
// cycle uploads the positions again. Pin and boundary changes (refresh_constraints) re-send the
// movable flags, and every device cycle compares the options' cycle parameters with the
// backend's and re-sends them when they changed (live tuning), so the device never runs on a
// state the host has left.
#include "core/smoother/detail/smoother_device.h"

#include <chrono>

#include "core/mesh/error.h"
#ifdef MESHSMOOTH_HAVE_CUDA
#include "core/cuda/cuda_sso.h"
#endif

namespace meshsmooth {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return 1e3 * std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

bool operator==(const BackendCycleParams& a, const BackendCycleParams& b) {
  return a.cycle == b.cycle && a.guard.enabled == b.guard.enabled &&
         a.guard.partial_rounds == b.guard.partial_rounds;
}

BackendCycleParams backend_cycle_params(const SmoothOptions& effective) {
  BackendCycleParams p;
  p.cycle = sso_cycle_params(effective);
  p.guard = effective.guard;
  return p;
}

CudaProbe probe_cuda() {
#ifdef MESHSMOOTH_HAVE_CUDA
  return cuda_device_info();
#else
  return {false, "this build has no CUDA backend (nvcc was not found at configure time)"};
#endif
}

std::unique_ptr<CycleBackend> make_cuda_backend(std::string* why_not) {
  const CudaProbe probe = probe_cuda();
  if (!probe.available) {
    *why_not = "no CUDA device: " + probe.message;
    return nullptr;
  }
#ifdef MESHSMOOTH_HAVE_CUDA
  return std::make_unique<CudaSsoBackend>();
#else
  return nullptr;  // unreachable: the probe says unavailable without CUDA
#endif
}

// ---- the device SSO method ---------------------------------------------------------------------

void DeviceSso::use_backend(std::unique_ptr<CycleBackend> backend) {
  backend_ = std::move(backend);
  tried_ = true;
  missing_ = backend_ ? "" : "no device backend";
  uploaded_ = positions_current_ = movable_current_ = host_stale_ = false;
  status_.backend = backend_ ? backend_->name() : "";
  status_.last_on_device = false;
}

void DeviceSso::ensure_backend(CycleDevice device) {
  if (!tried_) {
    tried_ = true;
    backend_ = make_cuda_backend(&missing_);
    if (backend_) status_.backend = backend_->name();
  }
  if (!backend_) {
    status_.cpu_reason = missing_;
    status_.last_on_device = false;
    if (device == CycleDevice::Cuda) throw MeshError(missing_);
  }
}

bool DeviceSso::runs_next_cycle(SmootherState& state, const CycleMethod& cpu, CycleDevice device,
                                size_t& known_invalid) {
  if (device == CycleDevice::Cpu) {
    status_.last_on_device = false;
    return false;
  }
  ensure_backend(device);  // throws for device cuda without one
  if (!backend_) return false;
  const SmoothOptions& eff = state.options;
  std::string refusal = cpu.device_refusal(eff);
  if (refusal.empty()) refusal = backend_->unsupported(backend_cycle_params(eff));
  if (!refusal.empty() && device == CycleDevice::Cuda) throw MeshError("device cuda: " + refusal);
  std::string why = refusal;
  // A default-variant cycle without the guard may need the untangling node search, which is
  // sequential (the planar SSO method): such cycles run on the CPU, which keeps the results the
  // CPU Smoother's. The guard acts from the first valid state on.
  if (why.empty() && eff.sso.variant == SsoVariant::Default) {
    if (!eff.guard.enabled) {
      why = "guard off: cycles that may need the node search run on the CPU";
    } else {
      if (known_invalid == kInvalidUnknown) {
        sync_host(state.mesh);
        known_invalid = count_invalid_elements(state.mesh);
      }
      if (known_invalid > 0) why = "tangled: untangling cycles run on the CPU";
    }
  }
  status_.cpu_reason = why;
  status_.last_on_device = why.empty();
  return why.empty();
}

CycleReport DeviceSso::step(SmootherState& state) {
  CycleBackend& b = *backend_;
  const BackendCycleParams params = backend_cycle_params(state.options);
  // Whatever the host changed since the backend last saw the state goes up first. A stale device
  // copy means the host's is current (the invariant), so no download is needed for it.
  if (!uploaded_) {
    const auto tu = Clock::now();
    b.upload(state.mesh, state.movable, params);
    status_.transfer_ms += ms_since(tu);
    status_.uploads++;
    uploaded_ = positions_current_ = movable_current_ = true;
    params_ = params;
  } else {
    if (!positions_current_) {
      const auto tu = Clock::now();
      b.upload_positions(state.mesh.points);
      status_.transfer_ms += ms_since(tu);
      status_.uploads++;
      positions_current_ = true;
    }
    if (!movable_current_) {
      b.set_movable(state.movable);
      movable_current_ = true;
    }
    if (params_ != params) {
      b.set_params(params);
      params_ = params;
    }
  }
  CycleReport r = b.cycle();
  // The backend now holds the state and the host's copy is stale.
  host_stale_ = true;
  status_.cycles_on_device++;
  status_.device_ms = b.device_ms();
  return r;
}

void DeviceSso::positions_changed() {
  positions_current_ = host_stale_ = false;
}

void DeviceSso::sync_host(Mesh& mesh) {
  if (!host_stale_) return;
  const auto t0 = Clock::now();
  backend_->download_positions(mesh.points);
  host_stale_ = false;
  status_.transfer_ms += ms_since(t0);
  status_.downloads++;
}

void DeviceSso::host_takes_positions(Mesh& mesh) {
  sync_host(mesh);
  positions_current_ = false;
}

void DeviceSso::restore_checkpoint() {
  backend_->restore_checkpoint();
  positions_current_ = true;
  host_stale_ = true;
}

}  // namespace meshsmooth
