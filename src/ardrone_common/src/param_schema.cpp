#include "ardrone_common/param_schema.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>

namespace ardrone_common
{
namespace
{
std::string number(double v)
{
  if (std::isnan(v))
  {
    return ".nan";
  }
  if (std::isinf(v))
  {
    return v > 0 ? ".inf" : "-.inf";
  }
  std::ostringstream os;
  os << std::setprecision(12) << v;
  return os.str();
}

std::string withUnit(const std::string& text, const std::string& unit)
{
  return unit.empty() ? text : text + " " + unit;
}

std::string typeText(const ParamInfo& info)
{
  switch (info.type)
  {
    case ParamType::kNumber:
      return "number";
    case ParamType::kInteger:
      return "integer";
    case ParamType::kBool:
      return "bool";
    case ParamType::kString:
      return "string";
    case ParamType::kNumberList:
      return info.list_size > 0 ? "list of " + std::to_string(info.list_size) + " numbers" : "list of numbers";
    case ParamType::kIntegerList:
      return info.list_size > 0 ? "list of " + std::to_string(info.list_size) + " integers" : "list of integers";
  }
  return "value";
}

// Range check of one number in the file's units.
void checkRange(double v, const ParamInfo& info, const ParamSchema& schema, const std::string& key)
{
  if (std::isnan(v) || (std::isinf(v) && !info.allow_infinite))
  {
    schema.fail(key, "must be a finite number, got " + number(v));
  }
  const bool low = info.min_exclusive ? !(v > info.min) : !(v >= info.min);
  const bool high = info.max_exclusive ? !(v < info.max) : !(v <= info.max);
  if (low || high)
  {
    schema.fail(key, "must be " + withUnit(info.rangeText(), info.unit) + ", got " + number(v));
  }
}

double parseNumber(const YAML::Node& n, const ParamInfo& info, const ParamSchema& schema, const std::string& key)
{
  if (!n.IsScalar() || isQuotedString(n))
  {
    schema.fail(key, "must be a number");
  }
  const std::string& text = n.Scalar();
  double v = 0.0;
  if (text == ".nan" || text == ".NaN" || text == ".NAN")
  {
    v = std::numeric_limits<double>::quiet_NaN();
  }
  else
  {
    try
    {
      v = n.as<double>();
    }
    catch (const YAML::Exception&)
    {
      schema.fail(key, "must be a number, got '" + text + "'");
    }
  }
  checkRange(v, info, schema, key);
  return v;
}

int64_t parseInteger(const YAML::Node& n, const ParamInfo& info, const ParamSchema& schema, const std::string& key)
{
  if (!n.IsScalar() || isQuotedString(n))
  {
    schema.fail(key, "must be an integer");
  }
  int64_t v = 0;
  try
  {
    v = n.as<int64_t>();
  }
  catch (const YAML::Exception&)
  {
    schema.fail(key, "must be an integer, got '" + n.Scalar() + "'");
  }
  checkRange(static_cast<double>(v), info, schema, key);
  return v;
}

std::string showList(const double* data, std::size_t n, double scale)
{
  std::string out = "[";
  for (std::size_t i = 0; i < n; ++i)
  {
    out += (i > 0 ? ", " : "") + number(data[i] / scale);
  }
  return out + "]";
}

// Reads a sequence of numbers into data[0..n) (n = 0: into *vec, any length).
void readNumberList(const YAML::Node& n, const ParamInfo& info, const ParamSchema& schema, double* data,
                    std::vector<double>* vec)
{
  const std::string expected = "must be a " + typeText(info);
  if (!n.IsSequence() || (info.list_size > 0 && n.size() != info.list_size))
  {
    schema.fail(info.key, expected);
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < n.size(); ++i)
  {
    if (!n[i].IsScalar() || isQuotedString(n[i]))
    {
      schema.fail(info.key, expected);
    }
    values.push_back(parseNumber(n[i], info, schema, info.key + "[" + std::to_string(i) + "]") * info.scale);
  }
  if (vec != nullptr)
  {
    *vec = values;
  }
  else
  {
    std::copy(values.begin(), values.end(), data);
  }
}
}  // namespace

ParamError::ParamError(const std::string& context, const std::string& key, const std::string& reason)
    : std::invalid_argument((context.empty() ? std::string() : context + ": ") +
                            (key.empty() ? reason : "key '" + key + "' " + reason)),
      key_(key),
      reason_(reason)
{
}

ParamError::ParamError(Whole, const std::string& message, const std::string& key, const std::string& reason)
    : std::invalid_argument(message), key_(key), reason_(reason)
{
}

ParamError ParamError::withMessage(const std::string& message, const std::string& key, const std::string& reason)
{
  return ParamError(Whole{}, message, key, reason);
}

bool isQuotedString(const YAML::Node& node)
{
  return node.IsScalar() && node.Tag() == "!";
}

std::string ParamInfo::rangeText() const
{
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (has_min && has_max)
  {
    return std::string("in ") + (min_exclusive ? "(" : "[") + number(min) + ", " + number(max) +
           (max_exclusive ? ")" : "]");
  }
  if (has_min)
  {
    return (min_exclusive ? "> " : ">= ") + number(min);
  }
  if (has_max)
  {
    return (max_exclusive ? "< " : "<= ") + number(max);
  }
  return "";
}

ParamSchema::Entry::Entry(ParamInfo info, ReadFn read, CheckFn check, ShowFn show)
    : info_(std::move(info)), read_(std::move(read)), check_(std::move(check)), show_(std::move(show))
{
}

ParamSchema::Entry& ParamSchema::Entry::unit(const std::string& u)
{
  info_.unit = u;
  return *this;
}

ParamSchema::Entry& ParamSchema::Entry::doc(const std::string& d)
{
  info_.doc = d;
  return *this;
}

ParamSchema::Entry& ParamSchema::Entry::required()
{
  info_.required = true;
  return *this;
}

ParamSchema::Entry& ParamSchema::Entry::min(double lo)
{
  info_.min = lo;
  info_.min_exclusive = false;
  return *this;
}

ParamSchema::Entry& ParamSchema::Entry::above(double lo)
{
  info_.min = lo;
  info_.min_exclusive = true;
  return *this;
}

ParamSchema::Entry& ParamSchema::Entry::max(double hi)
{
  info_.max = hi;
  info_.max_exclusive = false;
  return *this;
}

ParamSchema::Entry& ParamSchema::Entry::below(double hi)
{
  info_.max = hi;
  info_.max_exclusive = true;
  return *this;
}

ParamSchema::Entry& ParamSchema::Entry::range(double lo, double hi)
{
  return min(lo).max(hi);
}

ParamSchema::Entry& ParamSchema::Entry::allowInfinite()
{
  info_.allow_infinite = true;
  return *this;
}

ParamSchema::Entry& ParamSchema::Entry::oneOf(const std::vector<std::string>& choices)
{
  info_.choices = choices;
  return *this;
}

ParamSchema::Entry& ParamSchema::Entry::scale(double s)
{
  info_.scale = s;
  info_.default_text = show_(info_);
  return *this;
}

ParamSchema::ParamSchema(std::string context, char separator) : context_(std::move(context)), separator_(separator) {}

void ParamSchema::fail(const std::string& key, const std::string& reason) const
{
  throw ParamError(context_, key, reason);
}

ParamSchema::Entry& ParamSchema::push(ParamInfo info, Entry::ReadFn read, Entry::CheckFn check, Entry::ShowFn show)
{
  if (info.key.empty() || find(info.key) != nullptr)
  {
    throw std::logic_error(context_ + ": parameter key '" + info.key + "' is empty or declared twice");
  }
  info.default_text = show(info);
  entries_.push_back(
      std::unique_ptr<Entry>(new Entry(std::move(info), std::move(read), std::move(check), std::move(show))));
  return *entries_.back();
}

ParamSchema::Entry& ParamSchema::add(const std::string& key, double& field)
{
  ParamInfo info;
  info.key = key;
  info.type = ParamType::kNumber;
  double* f = &field;
  return push(
      info,
      [f](const YAML::Node& n, const ParamInfo& i, const ParamSchema& s)
      { *f = parseNumber(n, i, s, i.key) * i.scale; },
      [f](const ParamInfo& i, const ParamSchema& s) { checkRange(*f / i.scale, i, s, i.key); },
      [f](const ParamInfo& i) { return number(*f / i.scale); });
}

ParamSchema::Entry& ParamSchema::add(const std::string& key, int& field)
{
  ParamInfo info;
  info.key = key;
  info.type = ParamType::kInteger;
  info.min = std::numeric_limits<int>::min();
  info.max = std::numeric_limits<int>::max();
  int* f = &field;
  return push(
      info,
      [f](const YAML::Node& n, const ParamInfo& i, const ParamSchema& s)
      { *f = static_cast<int>(parseInteger(n, i, s, i.key)); },
      [f](const ParamInfo& i, const ParamSchema& s) { checkRange(*f, i, s, i.key); },
      [f](const ParamInfo&) { return std::to_string(*f); });
}

ParamSchema::Entry& ParamSchema::add(const std::string& key, int64_t& field)
{
  ParamInfo info;
  info.key = key;
  info.type = ParamType::kInteger;
  int64_t* f = &field;
  return push(
      info, [f](const YAML::Node& n, const ParamInfo& i, const ParamSchema& s) { *f = parseInteger(n, i, s, i.key); },
      [f](const ParamInfo& i, const ParamSchema& s) { checkRange(static_cast<double>(*f), i, s, i.key); },
      [f](const ParamInfo&) { return std::to_string(*f); });
}

ParamSchema::Entry& ParamSchema::add(const std::string& key, uint64_t& field)
{
  ParamInfo info;
  info.key = key;
  info.type = ParamType::kInteger;
  info.min = 0.0;
  uint64_t* f = &field;
  return push(
      info,
      [f](const YAML::Node& n, const ParamInfo& i, const ParamSchema& s)
      { *f = static_cast<uint64_t>(parseInteger(n, i, s, i.key)); },
      [f](const ParamInfo& i, const ParamSchema& s) { checkRange(static_cast<double>(*f), i, s, i.key); },
      [f](const ParamInfo&) { return std::to_string(*f); });
}

ParamSchema::Entry& ParamSchema::add(const std::string& key, bool& field)
{
  ParamInfo info;
  info.key = key;
  info.type = ParamType::kBool;
  bool* f = &field;
  return push(
      info,
      [f](const YAML::Node& n, const ParamInfo& i, const ParamSchema& s)
      {
        if (!n.IsScalar() || isQuotedString(n))
        {
          s.fail(i.key, "must be true or false");
        }
        try
        {
          *f = n.as<bool>();
        }
        catch (const YAML::Exception&)
        {
          s.fail(i.key, "must be true or false, got '" + n.Scalar() + "'");
        }
      },
      [](const ParamInfo&, const ParamSchema&) {},
      [f](const ParamInfo&) { return std::string(*f ? "true" : "false"); });
}

ParamSchema::Entry& ParamSchema::add(const std::string& key, std::string& field)
{
  ParamInfo info;
  info.key = key;
  info.type = ParamType::kString;
  std::string* f = &field;
  const auto check = [](const std::string& v, const ParamInfo& i, const ParamSchema& s)
  {
    if (!i.choices.empty() && std::find(i.choices.begin(), i.choices.end(), v) == i.choices.end())
    {
      std::string list;
      for (const std::string& c : i.choices)
      {
        list += (list.empty() ? "'" : ", '") + c + "'";
      }
      s.fail(i.key, "must be one of " + list + ", got '" + v + "'");
    }
  };
  return push(
      info,
      [f, check](const YAML::Node& n, const ParamInfo& i, const ParamSchema& s)
      {
        if (!n.IsScalar())
        {
          s.fail(i.key, "must be a string");
        }
        check(n.Scalar(), i, s);
        *f = n.Scalar();
      },
      [f, check](const ParamInfo& i, const ParamSchema& s) { check(*f, i, s); },
      [f](const ParamInfo&) { return "'" + *f + "'"; });
}

ParamSchema::Entry& ParamSchema::addDoubles(const std::string& key, double* data, std::size_t n)
{
  ParamInfo info;
  info.key = key;
  info.type = ParamType::kNumberList;
  info.list_size = n;
  return push(
      info,
      [data](const YAML::Node& node, const ParamInfo& i, const ParamSchema& s)
      { readNumberList(node, i, s, data, nullptr); },
      [data, n](const ParamInfo& i, const ParamSchema& s)
      {
        for (std::size_t k = 0; k < n; ++k)
        {
          checkRange(data[k] / i.scale, i, s, i.key);
        }
      },
      [data, n](const ParamInfo& i) { return showList(data, n, i.scale); });
}

ParamSchema::Entry& ParamSchema::add(const std::string& key, std::vector<double>& field)
{
  ParamInfo info;
  info.key = key;
  info.type = ParamType::kNumberList;
  std::vector<double>* f = &field;
  return push(
      info,
      [f](const YAML::Node& node, const ParamInfo& i, const ParamSchema& s) { readNumberList(node, i, s, nullptr, f); },
      [f](const ParamInfo& i, const ParamSchema& s)
      {
        for (double v : *f)
        {
          checkRange(v / i.scale, i, s, i.key);
        }
      },
      [f](const ParamInfo& i) { return showList(f->data(), f->size(), i.scale); });
}

ParamSchema::Entry& ParamSchema::add(const std::string& key, Eigen::Vector3d& field)
{
  return addDoubles(key, field.data(), 3);
}

ParamSchema::Entry& ParamSchema::addInts(const std::string& key, int* data, std::size_t n)
{
  ParamInfo info;
  info.key = key;
  info.type = ParamType::kIntegerList;
  info.list_size = n;
  return push(
      info,
      [data, n](const YAML::Node& node, const ParamInfo& i, const ParamSchema& s)
      {
        if (!node.IsSequence() || node.size() != n)
        {
          s.fail(i.key, "must be a " + typeText(i));
        }
        std::vector<int> values;
        for (std::size_t k = 0; k < n; ++k)
        {
          values.push_back(static_cast<int>(parseInteger(node[k], i, s, i.key + "[" + std::to_string(k) + "]")));
        }
        std::copy(values.begin(), values.end(), data);
      },
      [data, n](const ParamInfo& i, const ParamSchema& s)
      {
        for (std::size_t k = 0; k < n; ++k)
        {
          checkRange(data[k], i, s, i.key);
        }
      },
      [data, n](const ParamInfo&)
      {
        std::string out = "[";
        for (std::size_t k = 0; k < n; ++k)
        {
          out += (k > 0 ? ", " : "") + std::to_string(data[k]);
        }
        return out + "]";
      });
}

ParamSchema& ParamSchema::ignore(const std::string& key)
{
  ignored_.push_back(key);
  return *this;
}

std::vector<std::string> ParamSchema::split(const std::string& key) const
{
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while (true)
  {
    const std::string::size_type end = key.find(separator_, start);
    parts.push_back(key.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos)
    {
      return parts;
    }
    start = end + 1;
  }
}

std::vector<std::string> ParamSchema::read(const YAML::Node& root) const
{
  if (root && !root.IsNull() && !root.IsMap())
  {
    fail("", "the configuration must be a map of keys");
  }
  for (const auto& entry : entries_)
  {
    const ParamInfo& info = entry->info_;
    const std::vector<std::string> parts = split(info.key);
    YAML::Node node = root;
    std::string path;
    bool present = root && root.IsMap();
    for (std::size_t i = 0; present && i < parts.size(); ++i)
    {
      if (i > 0)
      {
        if (!node.IsMap())
        {
          fail(path, "must be a map");
        }
        path += separator_;
      }
      path += parts[i];
      const YAML::Node next = node[parts[i]];
      present = next && !next.IsNull();
      node.reset(next);
    }
    if (!present)
    {
      if (info.required)
      {
        fail(info.key, "is missing (required)");
      }
      continue;
    }
    entry->read_(node, info, *this);
  }
  std::vector<std::string> unknown;
  if (root && root.IsMap())
  {
    listUnknown(root, "", &unknown);
  }
  std::sort(unknown.begin(), unknown.end());
  return unknown;
}

void ParamSchema::listUnknown(const YAML::Node& node, const std::string& prefix, std::vector<std::string>* out) const
{
  for (const auto& kv : node)
  {
    const std::string path = prefix + kv.first.Scalar();
    const auto under = [&path, this](const std::string& key)
    { return key.size() > path.size() && key.compare(0, path.size(), path) == 0 && key[path.size()] == separator_; };
    const auto covers = [&path, this](const std::string& key)
    {
      return key == path ||
             (path.size() > key.size() && path.compare(0, key.size(), key) == 0 && path[key.size()] == separator_);
    };
    if (find(path) != nullptr || std::any_of(ignored_.begin(), ignored_.end(), covers))
    {
      continue;
    }
    const bool is_parent =
        std::any_of(entries_.begin(), entries_.end(), [&under](const auto& e) { return under(e->info_.key); });
    if (kv.second.IsMap() && kv.second.size() > 0)
    {
      listUnknown(kv.second, path + separator_, out);  // an unknown sub-tree is reported leaf by leaf
    }
    else if (!is_parent)
    {
      out->push_back(path);
    }
  }
}

std::vector<std::string> ParamSchema::readText(const std::string& yaml_text) const
{
  YAML::Node root;
  try
  {
    root = YAML::Load(yaml_text);
  }
  catch (const YAML::Exception& e)
  {
    fail("", std::string("YAML parse error: ") + e.what());
  }
  return read(root);
}

std::vector<std::string> ParamSchema::readFile(const std::string& path) const
{
  std::ifstream in(path);
  if (!in)
  {
    throw ParamError(path, "", "cannot read the configuration file");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  try
  {
    return readText(ss.str());
  }
  catch (const ParamError& e)
  {
    throw ParamError(path + ": " + context_, e.key(), e.reason());
  }
}

void ParamSchema::check() const
{
  for (const auto& entry : entries_)
  {
    entry->check_(entry->info_, *this);
  }
}

std::vector<ParamInfo> ParamSchema::params() const
{
  std::vector<ParamInfo> out;
  for (const auto& entry : entries_)
  {
    out.push_back(entry->info_);
  }
  return out;
}

std::vector<std::string> ParamSchema::keys() const
{
  std::vector<std::string> out;
  for (const auto& entry : entries_)
  {
    out.push_back(entry->info_.key);
  }
  return out;
}

const ParamInfo* ParamSchema::find(const std::string& key) const
{
  for (const auto& entry : entries_)
  {
    if (entry->info_.key == key)
    {
      return &entry->info_;
    }
  }
  return nullptr;
}

std::string ParamSchema::describe() const
{
  std::ostringstream os;
  for (const auto& entry : entries_)
  {
    const ParamInfo& i = entry->info_;
    os << i.key << " (" << typeText(i);
    if (!i.unit.empty())
    {
      os << ", " << i.unit;
    }
    if (!i.rangeText().empty() &&
        (i.type == ParamType::kNumber || i.type == ParamType::kNumberList ||
         std::isfinite(i.min) != std::isfinite(i.max) || i.min > -2147483648.0 || i.max < 2147483647.0))
    {
      os << ", " << i.rangeText();
    }
    if (!i.choices.empty())
    {
      os << ", one of";
      for (const std::string& c : i.choices)
      {
        os << " " << c;
      }
    }
    os << (i.required ? ", required" : ", default " + i.default_text) << ")";
    if (!i.doc.empty())
    {
      os << ": " << i.doc;
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace ardrone_common
