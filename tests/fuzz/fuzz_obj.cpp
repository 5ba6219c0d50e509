// libFuzzer target for the OBJ parser (built and run by scripts/fuzz). Besides the shared checks,
// the file read in chunks (core/io/obj.cpp) must give what one pass gives: the same Mesh, or the
// same error message.
#include <cstring>

#include "fuzz_common.h"

namespace {

// The Mesh arrays and error message of one read, for comparing chunkings.
struct ObjOutcome {
  std::string error;
  meshsmooth::Mesh mesh;
};

ObjOutcome read_in_chunks(std::string_view text, size_t chunks) {
  ObjOutcome out;
  meshsmooth::ObjParseOptions options;
  options.chunks = chunks;
  try {
    meshsmooth::ReadReport report;
    out.mesh = meshsmooth::parse_obj(text, "fuzz.obj", report, options);
  } catch (const meshsmooth::MeshError& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const ObjOutcome one = read_in_chunks(text, 1);
  for (size_t chunks : {2, 5}) {
    const ObjOutcome many = read_in_chunks(text, chunks);
    if (many.error != one.error || many.mesh.elem_offsets != one.mesh.elem_offsets ||
        many.mesh.elem_nodes != one.mesh.elem_nodes ||
        many.mesh.points.size() != one.mesh.points.size() ||
        (!one.mesh.points.empty() &&
         std::memcmp(many.mesh.points.data(), one.mesh.points.data(),
                     one.mesh.points.size() * sizeof(meshsmooth::Vec3)) != 0))
      std::abort();
  }
  return meshsmooth::fuzz::run_one(data, size, meshsmooth::parse_obj, meshsmooth::write_obj,
                                   "fuzz.obj");
}
