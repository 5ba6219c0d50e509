// libFuzzer target for the OFF parser (built and run by scripts/fuzz).
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return meshsmooth::fuzz::run_one(data, size, meshsmooth::parse_off, meshsmooth::write_off,
                                   "fuzz.off");
}
