// The device SSO cycle method: the Smoother's planar SSO cycles on a device backend
// (core/smoother/cycle_backend.h; docs/gpu.md), and which copy of the positions is current.
// Internal to the Smoother (core/smoother/smoother.cpp).
#pragma once
#include <memory>
#include <string>

#include "core/smoother/cycle_backend.h"
#include "core/smoother/cycle_method.h"
#include "core/smoother/smoother.h"

namespace meshsmooth {

/// The invalid count of the host's positions when nothing measured it.
constexpr size_t kInvalidUnknown = size_t(-1);

/// Invariant: at least one of the two copies of the positions is current; host_stale() and a
/// stale device copy are never both true.
class DeviceSso final : public CycleMethod {
 public:
  /// Runs the cycles on `backend` from now on (null: none); it holds nothing yet.
  void use_backend(std::unique_ptr<CycleBackend> backend);
  /// Whether the next cycle runs here under `device` (else on `cpu`, the CPU method of the
  /// options), and why not in the status. Makes the CUDA backend on first use. Throws MeshError
  /// under device cuda when there is no backend or `cpu` or the backend refuses the options.
  /// `known_invalid` is the invalid count of the host's positions; counted when unknown.
  bool runs_next_cycle(SmootherState& state, const CycleMethod& cpu, CycleDevice device,
                       size_t& known_invalid);
  /// One cycle on the backend's positions (uploading what the host changed first).
  CycleReport step(SmootherState& state) override;
  /// The host moved the nodes (its copy is current): the device's copy is stale.
  void positions_changed() override;
  /// The movable flags are sent again before the next cycle.
  void constraints_changed(const SmoothOptions&, const Mesh&, std::vector<uint8_t>&) override {
    movable_current_ = false;
  }
  /// Brings mesh.points up to date after device cycles: the first read of the host's copy
  /// downloads it.
  void sync_host(Mesh& mesh);
  /// The host is about to move the nodes: the positions come back and the device's go stale.
  void host_takes_positions(Mesh& mesh);
  /// Whether the state is on the device only (the host's copy is stale).
  bool holds_state() const { return host_stale_; }
  /// run()'s best state, kept on the device: no transfer per improving cycle.
  void store_checkpoint() { backend_->store_checkpoint(); }
  void restore_checkpoint();
  const DeviceStatus& status() const { return status_; }

 private:
  void ensure_backend(CycleDevice device);
  std::unique_ptr<CycleBackend> backend_;
  bool tried_ = false;              ///< make_cuda_backend was called (or a backend was given)
  std::string missing_;             ///< why there is no backend
  bool uploaded_ = false;           ///< the backend holds this mesh
  bool positions_current_ = false;  ///< the backend's positions are the state
  bool host_stale_ = false;         ///< mesh.points is behind the backend's positions
  bool movable_current_ = false;    ///< the backend's movable flags are the state's
  BackendCycleParams params_;       ///< the backend's parameters (with uploaded_)
  DeviceStatus status_;
};

}  // namespace meshsmooth
