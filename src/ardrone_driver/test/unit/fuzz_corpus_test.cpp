#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../fuzz/fuzz_targets.h"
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

// Replays the committed, minimised libFuzzer corpus (scripts/fuzz) through the same bodies: each
// input must keep every property, and (under the sanitizer build of scripts/fuzz) stay clean.
void replay(const std::string& target, bool (*body)(const uint8_t*, size_t))
{
  const fs::path dir = fs::path(ARDRONE_DRIVER_TEST_DATA) / "fuzz_corpus" / target;
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  size_t n = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
  {
    const std::vector<uint8_t> d = readFile(e.path());
    EXPECT_TRUE(body(d.data(), d.size())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 10u) << "corpus of " << target << " is nearly empty: run FUZZ_TARGETS=" << target
                    << " FUZZ_UPDATE_CORPUS=1 scripts/fuzz";
}

TEST(FuzzCorpus, Navdata)
{
  replay("navdata", fuzzNavdata);
}

TEST(FuzzCorpus, Pave)
{
  replay("pave", fuzzPave);
}

TEST(FuzzCorpus, At)
{
  replay("at", fuzzAt);
}

// The UVLC decoder's corpus (target "uvlc").
TEST(FuzzCorpus, Uvlc)
{
  replay("uvlc", fuzzUvlc);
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

TEST(FuzzCorpus, RealCapturesKeepTheProperties)
{
  for (const char* f : {"navdata.bin", "pave.bin", "pave-68.bin"})
  {
    const std::vector<uint8_t> d = readFile(fs::path(ARDRONE_DRIVER_TEST_DATA) / f);
    ASSERT_FALSE(d.empty()) << f;
    EXPECT_TRUE(fuzzNavdata(d.data(), d.size())) << f;
    EXPECT_TRUE(fuzzPave(d.data(), d.size())) << f;
    EXPECT_TRUE(fuzzAt(d.data(), d.size())) << f;
  }
}

}  // namespace
}  // namespace ardrone_driver
