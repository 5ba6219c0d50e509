// libFuzzer target for the VTU parser (built and run by scripts/fuzz); the written file is read
// back in the base64 encoding, the one with headers to get right.
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  meshsmooth::WriteOptions binary;
  binary.binary = true;
  return meshsmooth::fuzz::run_one(data, size, meshsmooth::parse_vtu, meshsmooth::write_vtu,
                                   "fuzz.vtu", binary);
}
