// libFuzzer target for the MSH parser (built and run by scripts/fuzz).
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Written back binary or ASCII, 4.1 or 2.2, by the input's last byte, so each writer is
  // exercised; binary 2.2 (4-byte tags: a tag above 2^31 - 1 is refused) only in the unit tests.
  meshsmooth::WriteOptions options;
  options.binary = size > 0 && (data[size - 1] & 1);
  options.msh_version = !options.binary && size > 0 && (data[size - 1] & 2) ? 22 : 41;
  return meshsmooth::fuzz::run_one(data, size, meshsmooth::parse_msh, meshsmooth::write_msh,
                                   "fuzz.msh", options);
}
