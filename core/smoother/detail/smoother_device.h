// The Smoother's device state (core/smoother/detail/smoother_device.cpp): the backend and which copy of the
// positions is current. Included by smoother.cpp only (the Smoother's destructor and moves need
// the complete type).
#pragma once
#include <memory>
#include <string>

#include "core/smoother/cycle_backend.h"
#include "core/smoother/smoother.h"

namespace ms {

/// Invariant: at least one of the two copies of the positions is current; `host_stale` and
/// `!positions_current` are never both true.
struct Smoother::Device {
  std::unique_ptr<CycleBackend> backend;
  bool tried = false;              ///< make_cuda_backend was called (or a backend was given)
  std::string missing;             ///< why there is no backend
  bool uploaded = false;           ///< the backend holds this mesh
  bool positions_current = false;  ///< the backend's positions are the state
  bool host_stale = false;         ///< mesh_.points is behind the backend's positions
  bool movable_current = false;    ///< the backend's movable flags are movable_
  BackendCycleParams params;       ///< the backend's parameters (with uploaded)
  DeviceStatus status;
};

}  // namespace ms
