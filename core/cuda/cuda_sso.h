// The CUDA backend of the SSO cycle: the CycleBackend (core/smoother/cycle_backend.h) behind
// which the Smoother runs its planar cycles with `SmoothOptions::device` cuda or auto. A plain
// C++ interface: no CUDA type or header leaks out, so core users compile without nvcc.
//
// The mesh is uploaded once; positions stay on the device across cycles; each cycle is one
// kernel deforming every element into a per-corner buffer (eq. 3-6) and one gathering every node
// from its incident elements in CSR order (eq. 7, no atomics), then the validity guard on the
// device (the Smoother's: once the mesh is valid, offending nodes are pulled back halfway, then
// fully), then the report's figures (mean and minimum quality, invalid count, node moves) by
// device reductions. Every element and node does the same double-precision operations in the
// same order as the CPU code (device code built with -fmad=false, the host has no contraction
// either), so the positions equal the CPU Smoother's cycles bit for bit; tests/cuda/test_cuda.cpp
// asserts 1e-12. The reductions sum in a tree order, so the mean quality and mean move may differ
// from the CPU's in their last bits.
//
// Supported: planar meshes of any element size, metrics auto / radius-ratio / mean-ratio, weights
// equal / quality-gain, fixed boundary. Not on the device: slide boundary, the tangled-mesh node
// search, the finish pass and the polish (the Smoother runs them on the CPU).
#pragma once
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/smoother/cycle_backend.h"

namespace meshsmooth {

/// Whether a CUDA device can be used: `available` false with the reason in `message` (no
/// device, no driver); otherwise the device's name in `message`.
CudaProbe cuda_device_info();

class CudaSsoBackend final : public CycleBackend {
 public:
  /// Throws MeshError "no CUDA device: ..." when no device is usable.
  CudaSsoBackend();
  ~CudaSsoBackend() override;
  CudaSsoBackend(const CudaSsoBackend&) = delete;
  CudaSsoBackend& operator=(const CudaSsoBackend&) = delete;

  std::string name() const override { return name_; }
  std::string unsupported(const BackendCycleParams& params) const override;
  /// Throws MeshError for a surface mesh or unsupported parameters, std::runtime_error on a
  /// CUDA failure (as every member below).
  void upload(const Mesh& mesh, const std::vector<uint8_t>& movable,
              const BackendCycleParams& params) override;
  void upload_positions(const std::vector<Vec3>& points) override;
  void set_movable(const std::vector<uint8_t>& movable) override;
  void set_params(const BackendCycleParams& params) override;
  CycleReport cycle() override;
  void download_positions(std::vector<Vec3>& points) const override;
  void store_checkpoint() override;
  void restore_checkpoint() override;
  double device_ms() const override { return device_ms_; }

  /// `cycles` bare cycles (no report figures), for the benchmark; returns their device time in
  /// milliseconds (CUDA events).
  double run(int cycles);
  /// Mean and minimum element quality of the device positions under `metric` (auto,
  /// radius-ratio or mean-ratio), by a device reduction, and the number of invalid elements.
  /// The mean is summed in a tree order, so its last bits may differ from mean_min_quality's.
  void quality(Metric metric, double* mean, double* min, size_t* invalid) const;

 private:
  struct Impl;
  const Impl& state() const;  ///< throws std::logic_error before upload()
  std::string name_;
  std::unique_ptr<Impl> impl_;
  double device_ms_ = 0;
};

}  // namespace meshsmooth
