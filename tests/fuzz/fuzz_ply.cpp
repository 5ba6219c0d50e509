// libFuzzer target for the PLY parser (built and run by scripts/fuzz).
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // The input's last byte picks the writer (ASCII, binary little- or big-endian), so all three
  // are exercised.
  meshsmooth::WriteOptions options;
  options.binary = size > 0 && (data[size - 1] & 1);
  options.big_endian = size > 0 && (data[size - 1] & 2);
  return meshsmooth::fuzz::run_one(data, size, meshsmooth::parse_ply, meshsmooth::write_ply,
                                   "fuzz.ply", options);
}
