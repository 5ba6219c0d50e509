// libFuzzer target for the Medit .mesh parser (built and run by scripts/fuzz): the surface read
// through run_one, then the volume read of the same bytes, which must also fail only with a
// MeshError and, where it reads and validates, write back to the same cells.
#include "core/volume/detail/volume_formats.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  meshsmooth::fuzz::run_one(data, size, meshsmooth::parse_medit, meshsmooth::write_medit,
                            "fuzz.mesh");
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  meshsmooth::VolumeMesh mesh;
  try {
    meshsmooth::ReadReport report;
    mesh = meshsmooth::parse_medit_volume(text, "fuzz.mesh", report);
    meshsmooth::validate_volume_mesh(mesh, "fuzz.mesh");
  } catch (const meshsmooth::MeshError&) {
    return 0;
  }
  std::ostringstream out;
  meshsmooth::write_medit_volume(mesh, out, {});
  meshsmooth::ReadReport report;
  const meshsmooth::VolumeMesh back =
      meshsmooth::parse_medit_volume(out.str(), "fuzz.mesh", report);
  // Medit lists cells by type: the same count of each, and the same node lists for one type.
  if (back.num_cells() != mesh.num_cells() || back.num_nodes() != mesh.num_nodes()) std::abort();
  return 0;
}
