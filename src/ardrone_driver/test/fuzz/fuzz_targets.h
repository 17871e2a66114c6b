#ifndef ARDRONE_DRIVER_TEST_FUZZ_FUZZ_TARGETS_H
#define ARDRONE_DRIVER_TEST_FUZZ_FUZZ_TARGETS_H

#include <cstddef>
#include <cstdint>

namespace ardrone_driver
{
// Fuzz bodies shared by the libFuzzer targets (scripts/fuzz) and the corpus regression gtest.
// Each returns false when a property is violated; sanitizers catch memory errors and UB.

// decodeNavdata on the input; a decoded packet must re-encode and decode to the same bytes. The
// input is also cut into datagrams fed to a DroneLink with ticks in between: every AT command it
// emits must parse cleanly and pack into <= 1024-byte datagrams.
bool fuzzNavdata(const uint8_t* data, size_t size);

// PaveParser fed in chunks chosen by the input; every frame must re-encode and re-parse to itself,
// and the buffer must stay bounded.
bool fuzzPave(const uint8_t* data, size_t size);

// AtParser on the input as one datagram; each CONFIG and PCMD parsed must re-encode with
// AtEncoder and parse back to the same values.
bool fuzzAt(const uint8_t* data, size_t size);

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_TEST_FUZZ_FUZZ_TARGETS_H
