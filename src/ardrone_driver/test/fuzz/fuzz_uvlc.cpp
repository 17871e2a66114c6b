// libFuzzer entry point (built by scripts/fuzz with -fsanitize=fuzzer,address,undefined).
#include <cstdlib>

#include "uvlc_fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (!ardrone_driver::fuzzUvlc(data, size))
  {
    std::abort();
  }
  return 0;
}
