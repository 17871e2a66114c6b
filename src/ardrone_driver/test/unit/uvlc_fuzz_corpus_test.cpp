#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../fuzz/uvlc_fuzz_target.h"

namespace ardrone_driver
{
namespace
{
namespace fs = std::filesystem;

std::vector<uint8_t> readFile(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Replays the committed, minimised libFuzzer corpus of the UVLC decoder (scripts/fuzz, target
// "uvlc") through the same body: every input keeps every property.
TEST(FuzzCorpus, Uvlc)
{
  const fs::path dir = fs::path(ARDRONE_DRIVER_TEST_DATA) / "fuzz_corpus" / "uvlc";
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  size_t n = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
  {
    const std::vector<uint8_t> d = readFile(e.path());
    EXPECT_TRUE(fuzzUvlc(d.data(), d.size())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 10u) << "corpus of uvlc is nearly empty: run FUZZ_TARGETS=uvlc FUZZ_UPDATE_CORPUS=1 scripts/fuzz";
}

TEST(FuzzCorpus, UvlcEdgeInputs)
{
  const std::vector<uint8_t> empty;
  EXPECT_TRUE(fuzzUvlc(empty.data(), 0));
  for (uint8_t mode : {0x00, 0x03, 0x80, 0x83})
  {
    std::vector<uint8_t> d = {mode, 0x00, 0x80, 0x00, 0x00};
    EXPECT_TRUE(fuzzUvlc(d.data(), d.size()));
    d.resize(64, 0xFF);
    EXPECT_TRUE(fuzzUvlc(d.data(), d.size()));
  }
}

}  // namespace
}  // namespace ardrone_driver
