#ifndef ARDRONE_DRIVER_TEST_FUZZ_UVLC_FUZZ_TARGET_H
#define ARDRONE_DRIVER_TEST_FUZZ_UVLC_FUZZ_TARGET_H

#include <cstddef>
#include <cstdint>

namespace ardrone_driver
{
// Fuzz body for the AR.Drone 1.0 UVLC decoder (libFuzzer target "uvlc" and its corpus replay gtest):
// returns false when a property is violated (the fuzzer then aborts). Byte 0 chooses how the rest
// is cut into datagrams (1 to 4 word-aligned pieces) and whether each is PaVE-wrapped.
bool fuzzUvlc(const uint8_t* data, size_t size);
}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_TEST_FUZZ_UVLC_FUZZ_TARGET_H
