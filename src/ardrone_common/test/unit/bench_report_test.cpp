// The benchmark report: argument parsing, the one JSON layout, the table, and a directory that is created.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ardrone_common/bench_report.h"

namespace ardrone_common
{
namespace
{
bool parse(BenchArgs* args, std::vector<std::string> words)
{
  words.insert(words.begin(), "bench_test");
  std::vector<char*> argv;
  for (std::string& w : words)
  {
    argv.push_back(&w[0]);
  }
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  const bool ok = args->parse(static_cast<int>(argv.size()), argv.data());
  testing::internal::GetCapturedStderr();
  testing::internal::GetCapturedStdout();
  return ok;
}
}  // namespace

TEST(BenchArgs, OutDirOptionsAndFlags)
{
  BenchArgs args("test bench");
  args.option("seconds", "3", "measured time").flag("quiet", "no table");
  ASSERT_TRUE(parse(&args, {"--out", "/tmp/x", "--seconds", "1.5", "--quiet"}));
  EXPECT_EQ(args.outDir(), "/tmp/x");
  EXPECT_DOUBLE_EQ(args.getDouble("seconds"), 1.5);
  EXPECT_TRUE(args.has("quiet"));

  BenchArgs defaults;
  defaults.option("seconds", "3", "measured time").flag("quiet", "no table");
  ASSERT_TRUE(parse(&defaults, {}));
  EXPECT_EQ(defaults.outDir(), ".");
  EXPECT_EQ(defaults.get("seconds"), "3");
  EXPECT_FALSE(defaults.has("quiet"));
  EXPECT_THROW(defaults.get("nope"), std::invalid_argument);

  BenchArgs bad;
  bad.option("seconds", "3", "measured time");
  EXPECT_FALSE(parse(&bad, {"--frobnicate"}));
  EXPECT_FALSE(parse(&bad, {"--out"}));
  EXPECT_FALSE(parse(&bad, {"--help"}));
  ASSERT_TRUE(parse(&bad, {"--seconds", "soon"}));
  EXPECT_THROW(bad.getDouble("seconds"), std::invalid_argument);
  EXPECT_NE(bad.usage("bench_x").find("--seconds VALUE"), std::string::npos);
}

TEST(BenchReport, OneJsonLayoutAndATable)
{
  BenchReport report("demo", "a \"quoted\" description");
  report.add("predict_us", 1.25, "us");
  report.add("broken", std::numeric_limits<double>::quiet_NaN(), "");
  report.note("world", "gym");
  EXPECT_DOUBLE_EQ(report.value("predict_us"), 1.25);
  EXPECT_THROW(report.value("nope"), std::out_of_range);
  EXPECT_EQ(
      report.toJson(),
      "{\n  \"name\": \"demo\",\n  \"description\": \"a \\\"quoted\\\" description\",\n  \"figures\": {\n"
      "    \"predict_us\": {\"value\": 1.25, \"unit\": \"us\"},\n"
      "    \"broken\": {\"value\": null, \"unit\": \"\"}\n  },\n  \"notes\": {\n    \"world\": \"gym\"\n  }\n}\n");
  std::ostringstream table;
  report.printTable(table);
  EXPECT_NE(table.str().find("predict_us"), std::string::npos);
  EXPECT_NE(table.str().find("1.25  us"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("world: gym"), std::string::npos);
  EXPECT_EQ(BenchReport("empty", "").toJson(),
            "{\n  \"name\": \"empty\",\n  \"description\": \"\",\n  \"figures\": {},\n  \"notes\": {}\n}\n");
}

TEST(BenchReport, WriteCreatesTheDirectory)
{
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "ardrone_common_bench" / "a" / "b";
  std::filesystem::remove_all(dir.parent_path().parent_path());
  BenchReport report("demo", "d");
  report.add("x", 2.0, "m");
  const std::string path = report.write(dir.string());
  EXPECT_EQ(path, (dir / "demo.json").string());
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, report.toJson());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  // A path through a regular file cannot be created.
  EXPECT_THROW(report.write(path + "/sub"), std::runtime_error);
  std::filesystem::remove_all(dir.parent_path().parent_path());
}

}  // namespace ardrone_common
