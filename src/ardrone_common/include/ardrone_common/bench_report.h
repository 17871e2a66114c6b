#ifndef ARDRONE_COMMON_BENCH_REPORT_H
#define ARDRONE_COMMON_BENCH_REPORT_H

#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace ardrone_common
{
// The command line of a benchmark (`bench_<what> --out DIR [--name VALUE ...] [--flag ...]`): --out DIR (default
// ".") plus the options and flags the benchmark declares before parse().
class BenchArgs
{
public:
  explicit BenchArgs(std::string program_description = "");

  BenchArgs& option(const std::string& name, const std::string& default_value, const std::string& help);
  BenchArgs& flag(const std::string& name, const std::string& help);

  // Parses argv. On an unknown option or a missing value prints the usage to stderr and returns false
  // (the main then exits with 2); --help prints it to stdout and also returns false.
  bool parse(int argc, char** argv);

  const std::string& outDir() const
  {
    return out_dir_;
  }
  // The option's value (its default when not given). Throws std::invalid_argument for an undeclared name.
  const std::string& get(const std::string& name) const;
  // The option as a number; throws std::invalid_argument naming the option if it is not one.
  double getDouble(const std::string& name) const;
  bool has(const std::string& flag) const;
  std::string usage(const std::string& program) const;

private:
  struct Option
  {
    std::string value;
    std::string help;
    bool is_flag = false;
    bool set = false;
  };
  std::string description_;
  std::string out_dir_ = ".";
  std::map<std::string, Option> options_;
};

// The figures of one benchmark run, in one layout for every benchmark of the suite:
//   {"name": N, "description": D, "figures": {"<figure>": {"value": V, "unit": U}, ...}, "notes": {"k": "text"}}
// printed as a table and written to DIR/<name>.json. A non-finite value is written as null.
class BenchReport
{
public:
  BenchReport(std::string name, std::string description);

  void add(const std::string& figure, double value, const std::string& unit);
  // A fact that is not a number (the world file, the build type ...).
  void note(const std::string& key, const std::string& text);

  const std::string& name() const
  {
    return name_;
  }
  // The value of a figure added before; throws std::out_of_range if there is none.
  double value(const std::string& figure) const;

  void printTable(std::ostream& os) const;
  std::string toJson() const;
  // Creates `dir` (and its parents) and writes DIR/<name>.json through a temporary file and a rename. Returns the
  // path written; throws std::runtime_error naming the path on failure.
  std::string write(const std::string& dir) const;

private:
  struct Figure
  {
    std::string name;
    double value;
    std::string unit;
  };
  std::string name_;
  std::string description_;
  std::vector<Figure> figures_;
  std::vector<std::pair<std::string, std::string>> notes_;
};

// Prints the table, writes the JSON into args.outDir() and says where; returns the exit code of a benchmark's
// main (0, or 1 with the reason on stderr when the file cannot be written).
int finishBench(const BenchReport& report, const BenchArgs& args);

// JSON string literal of `text` (quotes and escapes).
std::string jsonString(const std::string& text);

}  // namespace ardrone_common

#endif  // ARDRONE_COMMON_BENCH_REPORT_H
