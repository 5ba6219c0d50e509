// The Smoother's planar SSO cycles on a device backend (core/smoother/cycle_backend.h; docs/gpu.md).
//
// Positions stay on the device across cycles. mesh_.points is the host's copy: after a device
// cycle it is stale (Device::host_stale), and sync_host() downloads it the first time anything on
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
#include "core/smoother/smoother.h"
#ifdef MESHSMOOTH_HAVE_CUDA
#include "core/cuda/cuda_sso.h"
#endif

namespace ms {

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

// ---- Smoother: the device side ------------------------------------------------------------------

const Mesh& Smoother::mesh() const {
  sync_host();
  return mesh_;
}

const DeviceStatus& Smoother::device_status() const {
  static const DeviceStatus kNone;
  return device_ ? device_->status : kNone;
}

std::string Smoother::device_label() const {
  const DeviceStatus& s = device_status();
  if (options_.device == CycleDevice::Cpu) return "CPU";
  if (s.last_on_device) return "GPU " + s.backend;
  return s.cpu_reason.empty() ? "CPU" : "CPU (" + s.cpu_reason + ")";
}

void Smoother::use_backend(std::unique_ptr<CycleBackend> backend) {
  host_takes_positions();  // the old backend's positions, if any, come back first
  if (!device_) device_ = std::make_unique<Device>();
  Device& d = *device_;
  d.backend = std::move(backend);
  d.tried = true;
  d.missing = d.backend ? "" : "no device backend";
  d.uploaded = d.positions_current = d.movable_current = d.host_stale = false;
  d.status.backend = d.backend ? d.backend->name() : "";
  d.status.last_on_device = false;
  // The status says where the next cycle runs (device cuda: refuses now, as the constructor).
  if (options_.device != CycleDevice::Cpu) cycle_on_device(effective_options(options_));
}

void Smoother::ensure_backend() {
  if (!device_) device_ = std::make_unique<Device>();
  Device& d = *device_;
  if (!d.tried) {
    d.tried = true;
    d.backend = make_cuda_backend(&d.missing);
    if (d.backend) d.status.backend = d.backend->name();
  }
  if (!d.backend) {
    d.status.cpu_reason = d.missing;
    d.status.last_on_device = false;
    if (options_.device == CycleDevice::Cuda) throw MeshError(d.missing);
  }
}

std::string Smoother::device_refusal(const SmoothOptions& eff) const {
  if (eff.method != SmoothMethod::Sso) return "only the sso method runs on the device";
  if (surface_) return "surface meshes (SSO-QEM) run on the CPU";
  if (options_.boundary.mode == BoundaryMode::Slide) return "boundary slide runs on the CPU";
  return device_->backend->unsupported(backend_cycle_params(eff));
}

bool Smoother::cycle_on_device(const SmoothOptions& eff) {
  if (options_.device == CycleDevice::Cpu) {
    if (device_) device_->status.last_on_device = false;
    return false;
  }
  ensure_backend();  // throws for device cuda without one
  Device& d = *device_;
  if (!d.backend) return false;
  const std::string refusal = device_refusal(eff);
  if (!refusal.empty() && options_.device == CycleDevice::Cuda)
    throw MeshError("device cuda: " + refusal);
  std::string why = refusal;
  // A default-variant cycle without the guard may need the untangling node search, which is
  // sequential (Smoother::sso_step): such cycles run on the CPU, which keeps the results the CPU
  // Smoother's. The guard acts from the first valid state on.
  if (why.empty() && eff.sso.variant == SsoVariant::Default) {
    if (!eff.guard.enabled) {
      why = "guard off: cycles that may need the node search run on the CPU";
    } else {
      if (known_invalid_ == kUnknown) {
        sync_host();
        known_invalid_ = count_invalid_elements(mesh_);
      }
      if (known_invalid_ > 0) why = "tangled: untangling cycles run on the CPU";
    }
  }
  d.status.cpu_reason = why;
  d.status.last_on_device = why.empty();
  return why.empty();
}

CycleReport Smoother::device_step(const SmoothOptions& eff) {
  const auto t0 = Clock::now();
  Device& d = *device_;
  CycleBackend& b = *d.backend;
  const BackendCycleParams params = backend_cycle_params(eff);
  // Whatever the host changed since the backend last saw the state goes up first. A stale device
  // copy means the host's is current (the invariant), so no download is needed for it.
  if (!d.uploaded) {
    const auto tu = Clock::now();
    b.upload(mesh_, movable_, params);
    d.status.transfer_ms += ms_since(tu);
    d.status.uploads++;
    d.uploaded = d.positions_current = d.movable_current = true;
    d.params = params;
  } else {
    if (!d.positions_current) {
      const auto tu = Clock::now();
      b.upload_positions(mesh_.points);
      d.status.transfer_ms += ms_since(tu);
      d.status.uploads++;
      d.positions_current = true;
    }
    if (!d.movable_current) {
      b.set_movable(movable_);
      d.movable_current = true;
    }
    if (d.params != params) {
      b.set_params(params);
      d.params = params;
    }
  }
  CycleReport r = b.cycle();
  // The CPU's caches of the positions (packed copy, prepared corners, invalid count) are out of
  // date; the backend now holds the state and the host's copy is stale.
  positions_changed();
  d.positions_current = true;
  d.host_stale = true;
  d.status.cycles_on_device++;
  d.status.device_ms = b.device_ms();
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

void Smoother::sync_host() const {
  if (!device_ || !device_->host_stale) return;
  const auto t0 = Clock::now();
  // mesh_.points is a cache of the backend's positions: refilling it changes no observable state,
  // which is why mesh() and the other readers can stay const.
  device_->backend->download_positions(const_cast<Mesh&>(mesh_).points);
  device_->host_stale = false;
  device_->status.transfer_ms += ms_since(t0);
  device_->status.downloads++;
}

void Smoother::host_takes_positions() {
  if (!device_) return;
  sync_host();
  device_->positions_current = false;
}

void Smoother::remember_best(BestState& best) {
  // Right after a device cycle the state is on the device only: a checkpoint there costs no
  // transfer. Otherwise the host's copy is current.
  best.on_device = device_ && device_->host_stale;
  if (best.on_device)
    device_->backend->store_checkpoint();
  else
    best.points = mesh_.points;
}

void Smoother::restore_best(BestState& best) {
  if (!best.on_device) {
    mesh_.points.swap(best.points);
    positions_changed();
    return;
  }
  device_->backend->restore_checkpoint();
  positions_changed();  // the CPU's caches are out of date, the host's copy with them
  device_->positions_current = true;
  device_->host_stale = true;
}

}  // namespace ms
