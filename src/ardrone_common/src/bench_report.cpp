#include "ardrone_common/bench_report.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace ardrone_common
{
BenchArgs::BenchArgs(std::string program_description) : description_(std::move(program_description)) {}

BenchArgs& BenchArgs::option(const std::string& name, const std::string& default_value, const std::string& help)
{
  options_[name] = Option{default_value, help, false, false};
  return *this;
}

BenchArgs& BenchArgs::flag(const std::string& name, const std::string& help)
{
  options_[name] = Option{"", help, true, false};
  return *this;
}

std::string BenchArgs::usage(const std::string& program) const
{
  std::ostringstream os;
  os << "usage: " << program << " [--out DIR]";
  for (const auto& kv : options_)
  {
    os << " [--" << kv.first << (kv.second.is_flag ? "" : " VALUE") << "]";
  }
  os << "\n";
  if (!description_.empty())
  {
    os << description_ << "\n";
  }
  os << "  --out DIR  directory for the JSON figures (created if missing; default .)\n";
  for (const auto& kv : options_)
  {
    os << "  --" << kv.first << "  " << kv.second.help;
    if (!kv.second.is_flag)
    {
      os << " (default " << kv.second.value << ")";
    }
    os << "\n";
  }
  return os.str();
}

bool BenchArgs::parse(int argc, char** argv)
{
  const std::string program = argc > 0 ? argv[0] : "bench";
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      std::cout << usage(program);
      return false;
    }
    const bool is_option = arg.size() > 2 && arg.compare(0, 2, "--") == 0;
    const auto it = is_option ? options_.find(arg.substr(2)) : options_.end();
    if (arg == "--out" && i + 1 < argc)
    {
      out_dir_ = argv[++i];
    }
    else if (it != options_.end() && it->second.is_flag)
    {
      it->second.set = true;
    }
    else if (it != options_.end() && i + 1 < argc)
    {
      it->second.value = argv[++i];
      it->second.set = true;
    }
    else
    {
      std::cerr << program << ": bad argument '" << arg << "'\n" << usage(program);
      return false;
    }
  }
  return true;
}

const std::string& BenchArgs::get(const std::string& name) const
{
  const auto it = options_.find(name);
  if (it == options_.end() || it->second.is_flag)
  {
    throw std::invalid_argument("no option --" + name + " was declared");
  }
  return it->second.value;
}

double BenchArgs::getDouble(const std::string& name) const
{
  const std::string& text = get(name);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == nullptr || *end != '\0' || errno != 0 || !std::isfinite(v))
  {
    throw std::invalid_argument("--" + name + " must be a number, got '" + text + "'");
  }
  return v;
}

bool BenchArgs::has(const std::string& flag) const
{
  const auto it = options_.find(flag);
  return it != options_.end() && it->second.set;
}

BenchReport::BenchReport(std::string name, std::string description)
    : name_(std::move(name)), description_(std::move(description))
{
}

void BenchReport::add(const std::string& figure, double value, const std::string& unit)
{
  figures_.push_back(Figure{figure, value, unit});
}

void BenchReport::note(const std::string& key, const std::string& text)
{
  notes_.emplace_back(key, text);
}

double BenchReport::value(const std::string& figure) const
{
  for (const Figure& f : figures_)
  {
    if (f.name == figure)
    {
      return f.value;
    }
  }
  throw std::out_of_range(name_ + ": no figure '" + figure + "'");
}

void BenchReport::printTable(std::ostream& os) const
{
  std::size_t width = name_.size();
  for (const Figure& f : figures_)
  {
    width = std::max(width, f.name.size());
  }
  const auto line = [&os, width](const std::string& a, const std::string& b, const std::string& c)
  {
    os << std::left << std::setw(static_cast<int>(width) + 2) << a << std::right << std::setw(14) << b << "  " << c
       << "\n";
  };
  line(name_, "value", "unit");
  for (const Figure& f : figures_)
  {
    std::ostringstream v;
    v << std::setprecision(6) << f.value;
    line(f.name, v.str(), f.unit);
  }
  for (const auto& n : notes_)
  {
    os << n.first << ": " << n.second << "\n";
  }
}

std::string jsonString(const std::string& text)
{
  std::string out = "\"";
  for (const char c : text)
  {
    switch (c)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        }
        else
        {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string BenchReport::toJson() const
{
  std::ostringstream os;
  os << "{\n  \"name\": " << jsonString(name_) << ",\n  \"description\": " << jsonString(description_)
     << ",\n  \"figures\": {";
  for (std::size_t i = 0; i < figures_.size(); ++i)
  {
    const Figure& f = figures_[i];
    os << (i > 0 ? "," : "") << "\n    " << jsonString(f.name) << ": {\"value\": ";
    if (std::isfinite(f.value))
    {
      os << std::setprecision(10) << f.value;
    }
    else
    {
      os << "null";
    }
    os << ", \"unit\": " << jsonString(f.unit) << "}";
  }
  os << (figures_.empty() ? "" : "\n  ") << "},\n  \"notes\": {";
  for (std::size_t i = 0; i < notes_.size(); ++i)
  {
    os << (i > 0 ? "," : "") << "\n    " << jsonString(notes_[i].first) << ": " << jsonString(notes_[i].second);
  }
  os << (notes_.empty() ? "" : "\n  ") << "}\n}\n";
  return os.str();
}

std::string BenchReport::write(const std::string& dir) const
{
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
  {
    throw std::runtime_error("cannot create " + dir + ": " + ec.message());
  }
  const std::string path = (std::filesystem::path(dir) / (name_ + ".json")).string();
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << toJson();
    if (!out)
    {
      throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec)
  {
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
  return path;
}

int finishBench(const BenchReport& report, const BenchArgs& args)
{
  report.printTable(std::cout);
  try
  {
    std::cout << "wrote " << report.write(args.outDir()) << "\n";
  }
  catch (const std::runtime_error& e)
  {
    std::cerr << "bench_" << report.name() << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace ardrone_common
