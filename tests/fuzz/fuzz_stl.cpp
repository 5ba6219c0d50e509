// libFuzzer target for the STL parser (built and run by scripts/fuzz). Anything but a clean
// MeshError is a bug. A mesh that parses and validates is written back as ASCII STL (binary
// rounds to float32, which may weld two nodes) and read again: STL numbers nodes by first use, and
// validation may have reversed the elements, so the check is on geometry: the same node count and
// every element's corners at the same positions, in the same order. (Crash corpus: a 1e27-sized
// triangle welded differently in its plane's frame.)
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  meshsmooth::Mesh mesh;
  try {
    meshsmooth::ReadReport report;
    mesh = meshsmooth::parse_stl(text, "fuzz.stl", report);
    meshsmooth::validate_mesh(mesh, "fuzz.stl");
  } catch (const meshsmooth::MeshError&) {
    return 0;
  }
  // As write_mesh does: a planar mesh held in its plane's frame is written in the world frame,
  // where it was welded (the frame's bounding box, and so the weld tolerance, differ).
  meshsmooth::move_to_frame(mesh, meshsmooth::MeshPlane{});
  std::ostringstream out;
  meshsmooth::WriteOptions ascii;
  ascii.ascii = true;
  meshsmooth::write_stl(mesh, out, ascii);
  meshsmooth::ReadReport report;
  const meshsmooth::Mesh back =
      meshsmooth::parse_stl(out.str(), "fuzz.stl", report);  // our own output
  if (back.num_nodes() != mesh.num_nodes() || back.elem_offsets != mesh.elem_offsets) std::abort();
  for (size_t k = 0; k < mesh.elem_nodes.size(); ++k) {
    const meshsmooth::Vec3 &p = mesh.points[mesh.elem_nodes[k]],
                           &q = back.points[back.elem_nodes[k]];
    if (!(p.x == q.x && p.y == q.y && p.z == q.z)) std::abort();
  }
  return 0;
}
