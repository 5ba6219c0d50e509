// The volume branch of `stats`, `convert` and `smooth`: each subcommand reads its input with
// read_mesh() and, on the VolumeMeshError a volume file gives, hands over to these.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/smoother/options.h"
#include "core/volume/volume_io.h"

namespace meshsmooth::cli {

/// Reads a volume mesh, printing every warning of the read to stderr as "meshsmooth: ...".
VolumeMesh load_volume_verbose(const std::string& path, VolumeReadReport* report = nullptr);

/// `stats` of a volume: cells per type under each metric, as a table or JSON.
void volume_stats(const std::string& file, bool json);

/// `convert` of a volume to another volume format (msh, vtk, mesh); `msh_version` 0 keeps the
/// input's (4.1 for other inputs).
void volume_convert(const std::string& in, const std::string& out, int msh_version);

/// `smooth` of a volume: the method, cycles, stretch and pins of `o` (boundary nodes fixed),
/// `threads` OpenMP threads (0: all), `msh_version` as volume_convert. Returns the run's JSON
/// report (before, after, per cycle).
nlohmann::json volume_smooth(const std::string& in, const std::string& out, const SmoothOptions& o,
                             int threads, int msh_version);

/// `generate` of a volume kind (tet-box, hex-grid, prism-tet): about `size` cells (0: the
/// kind's default), interior jitter `distortion` (a fraction of the cube side; unset: 0.3).
void volume_generate(const std::string& kind, const std::string& out, uint64_t seed, size_t size,
                     std::optional<double> distortion);

}  // namespace meshsmooth::cli
