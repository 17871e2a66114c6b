// libFuzzer entry point (built by scripts/fuzz with -fsanitize=fuzzer,address,undefined).
#include <cstdlib>

#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (!ardrone_driver::fuzzAt(data, size))
  {
    std::abort();
  }
  return 0;
}
