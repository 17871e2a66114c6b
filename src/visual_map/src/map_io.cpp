#include "visual_map/map_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <yaml-cpp/yaml.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace visual_map
{
namespace
{
constexpr char kFeatureMagic[8] = {'V', 'M', 'A', 'P', 'F', 'E', 'A', 'T'};

std::array<std::uint32_t, 256> makeCrcTable()
{
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i)
  {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k)
      c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}

class Writer
{
public:
  void u8(std::uint8_t v)
  {
    bytes.push_back(v);
  }
  void u32(std::uint32_t v)
  {
    for (int i = 0; i < 4; ++i)
      bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v)
  {
    for (int i = 0; i < 8; ++i)
      bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i32(std::int32_t v)
  {
    u32(static_cast<std::uint32_t>(v));
  }
  void f32(float v)
  {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    u32(u);
  }
  void f64(double v)
  {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    u64(u);
  }
  void raw(const void* p, std::size_t n)
  {
    const auto* b = static_cast<const std::uint8_t*>(p);
    bytes.insert(bytes.end(), b, b + n);
  }
  std::vector<std::uint8_t> bytes;
};

class Reader
{
public:
  Reader(const std::vector<std::uint8_t>& b, std::size_t end, const std::string& file) : b_(b), end_(end), file_(file)
  {
  }
  void need(std::size_t n) const
  {
    if (pos_ + n > end_)
      throw MapIoError(file_, "truncated (needs " + std::to_string(pos_ + n) + " bytes before the checksum, has " +
                                  std::to_string(end_) + ")");
  }
  std::uint8_t u8()
  {
    need(1);
    return b_[pos_++];
  }
  std::uint32_t u32()
  {
    need(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= static_cast<std::uint32_t>(b_[pos_++]) << (8 * i);
    return v;
  }
  std::uint64_t u64()
  {
    need(8);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
      v |= static_cast<std::uint64_t>(b_[pos_++]) << (8 * i);
    return v;
  }
  std::int32_t i32()
  {
    return static_cast<std::int32_t>(u32());
  }
  float f32()
  {
    const std::uint32_t u = u32();
    float v;
    std::memcpy(&v, &u, 4);
    return v;
  }
  double f64()
  {
    const std::uint64_t u = u64();
    double v;
    std::memcpy(&v, &u, 8);
    return v;
  }
  void raw(void* p, std::size_t n)
  {
    need(n);
    std::memcpy(p, b_.data() + pos_, n);
    pos_ += n;
  }
  std::size_t pos() const
  {
    return pos_;
  }

private:
  const std::vector<std::uint8_t>& b_;
  std::size_t end_;
  std::string file_;
  std::size_t pos_ = 0;
};

std::string join(const std::string& dir, const std::string& name)
{
  if (dir.empty() || dir.back() == '/')
    return dir + name;
  return dir + "/" + name;
}

void makeDirectories(const std::string& dir)
{
  std::string path;
  std::stringstream ss(dir);
  std::string part;
  if (!dir.empty() && dir[0] == '/')
    path = "/";
  while (std::getline(ss, part, '/'))
  {
    if (part.empty())
      continue;
    path += part + "/";
    if (::mkdir(path.c_str(), 0755) != 0 && errno != EEXIST)
      throw MapIoError(dir, std::string("cannot create directory: ") + std::strerror(errno));
  }
  struct stat st;
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw MapIoError(dir, "is not a directory");
}

void writeTemp(const std::string& tmp, const std::vector<std::uint8_t>& bytes, const std::string& name)
{
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0)
    throw MapIoError(name, std::string("cannot open for writing: ") + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size())
  {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0)
    {
      if (errno == EINTR)
        continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw MapIoError(name, "write failed: " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
  {
    ::unlink(tmp.c_str());
    throw MapIoError(name, "cannot flush to disk");
  }
}

void renameInto(const std::string& tmp, const std::string& path)
{
  if (::rename(tmp.c_str(), path.c_str()) != 0)
  {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw MapIoError(path, "cannot rename into place: " + why);
  }
}

std::vector<std::uint8_t> toBytes(const std::string& s)
{
  return std::vector<std::uint8_t>(s.begin(), s.end());
}

std::string hex32(std::uint32_t v)
{
  char buf[16];
  std::snprintf(buf, sizeof(buf), "%08x", v);
  return buf;
}

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc)
{
  static const std::array<std::uint32_t, 256> table = makeCrcTable();
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i)
    crc = table[(crc ^ data[i]) & 0xffu] ^ (crc >> 8);
  return ~crc;
}

std::vector<std::uint8_t> encodeFeatureFile(const FeatureMap& map)
{
  const DescriptorLayout& layout = map.layout();
  Writer w;
  w.raw(kFeatureMagic, sizeof(kFeatureMagic));
  w.u32(kFeatureFileVersion);
  w.f64(map.params().cell_size_m);
  w.u8(layout.cv_type == CV_8U ? 1 : 0);
  w.u8(0);
  w.u8(0);
  w.u8(0);
  w.u32(static_cast<std::uint32_t>(layout.set() ? layout.length : 0));
  w.u32(static_cast<std::uint32_t>(layout.type.size()));
  w.raw(layout.type.data(), layout.type.size());
  w.u64(map.size());
  for (const FeatureCell& c : map.cells())
  {
    w.i32(c.cell.x());
    w.i32(c.cell.y());
    w.f64(c.p_world_m.x());
    w.f64(c.p_world_m.y());
    w.f32(c.response);
    if (layout.cv_type == CV_32F)
      for (int k = 0; k < layout.length; ++k)
        w.f32(c.descriptor.at<float>(0, k));
    else
      w.raw(c.descriptor.ptr<std::uint8_t>(0), static_cast<std::size_t>(layout.length));
  }
  w.u32(crc32(w.bytes.data(), w.bytes.size()));
  return w.bytes;
}

void decodeFeatureFile(const std::vector<std::uint8_t>& bytes, const std::string& file, FeatureMap* map)
{
  if (bytes.size() < sizeof(kFeatureMagic) + 4 + 4 || std::memcmp(bytes.data(), kFeatureMagic, 8) != 0)
    throw MapIoError(file, "not a feature map file (magic VMAPFEAT missing)");
  Reader r(bytes, bytes.size() - 4, file);
  char magic[8];
  r.raw(magic, 8);
  const std::uint32_t version = r.u32();
  if (version != kFeatureFileVersion)
    throw MapIoError(file, "format version " + std::to_string(version) + ", this build reads version " +
                               std::to_string(kFeatureFileVersion));
  std::uint32_t stored = 0;
  for (int i = 0; i < 4; ++i)
    stored |= static_cast<std::uint32_t>(bytes[bytes.size() - 4 + i]) << (8 * i);
  const std::uint32_t actual = crc32(bytes.data(), bytes.size() - 4);
  if (stored != actual)
    throw MapIoError(file, "checksum mismatch (stored " + hex32(stored) + ", computed " + hex32(actual) +
                               "): truncated or corrupted");
  const double cell_size = r.f64();
  const std::uint8_t format = r.u8();
  r.u8();
  r.u8();
  r.u8();
  const std::uint32_t length = r.u32();
  const std::uint32_t name_length = r.u32();
  if (format > 1)
    throw MapIoError(file, "unknown descriptor format " + std::to_string(format));
  if (name_length > 64)
    throw MapIoError(file, "descriptor name of " + std::to_string(name_length) + " bytes");
  std::string name(name_length, '\0');
  r.raw(&name[0], name_length);
  const std::uint64_t count = r.u64();
  const std::size_t elem = format == 0 ? 4 : 1;
  const std::size_t record = 4 + 4 + 8 + 8 + 4 + elem * length;
  if (length > 4096 || count > (bytes.size() / record) + 1)
    throw MapIoError(file, "header claims " + std::to_string(count) + " cells of " + std::to_string(length) +
                               " elements, more than the file holds");
  if (r.pos() + count * record != bytes.size() - 4)
    throw MapIoError(
        file, "size " + std::to_string(bytes.size()) + " bytes does not match " + std::to_string(count) + " cells");

  FeatureMapParams params = map->params();
  params.cell_size_m = cell_size;
  try
  {
    params.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw MapIoError(file, e.what());
  }
  DescriptorLayout layout;
  layout.type = name;
  layout.cv_type = format == 0 ? CV_32F : CV_8U;
  layout.length = static_cast<int>(length);
  std::vector<FeatureCell> cells(count);
  for (FeatureCell& c : cells)
  {
    c.cell.x() = r.i32();
    c.cell.y() = r.i32();
    c.p_world_m.x() = r.f64();
    c.p_world_m.y() = r.f64();
    c.response = r.f32();
    c.descriptor = cv::Mat(1, layout.length, layout.cv_type);
    if (format == 0)
      for (int k = 0; k < layout.length; ++k)
        c.descriptor.at<float>(0, k) = r.f32();
    else
      r.raw(c.descriptor.ptr<std::uint8_t>(0), length);
  }
  FeatureMap next(params);
  if (count > 0 || length > 0)
  {
    if (length == 0)
      throw MapIoError(file, "cells without a descriptor length");
    try
    {
      next.assign(layout, std::move(cells));
    }
    catch (const std::invalid_argument& e)
    {
      throw MapIoError(file, e.what());
    }
  }
  *map = std::move(next);
}

void writeFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes)
{
  const std::string tmp = path + ".tmp";
  writeTemp(tmp, bytes, path);
  renameInto(tmp, path);
}

std::vector<std::uint8_t> readFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw MapIoError(path, "cannot be opened");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad())
    throw MapIoError(path, "read failed");
  return bytes;
}

void saveMapDirectory(const std::string& directory, const TextureMap& texture, const FeatureMap& features,
                      const ElevationMap& elevation)
{
  makeDirectories(directory);
  std::map<std::string, std::vector<std::uint8_t>> files;

  if (!texture.empty())
  {
    Eigen::Vector2d origin;
    const cv::Mat rgba = texture.mosaic(&origin);
    cv::Mat bgra;
    cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
    std::vector<std::uint8_t> png;
    if (!cv::imencode(".png", bgra, png))
      throw MapIoError(join(directory, kTexturePng), "PNG encoding failed");
    YAML::Emitter y;
    y << YAML::BeginMap;
    y << YAML::Key << "image" << YAML::Value << kTexturePng;
    y << YAML::Key << "resolution" << YAML::Value << YAML::Precision(17) << texture.params().resolution_m_per_px;
    y << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginSeq << origin.x() << origin.y() << 0.0
      << YAML::EndSeq;
    y << YAML::Key << "negate" << YAML::Value << 0;
    y << YAML::Key << "occupied_thresh" << YAML::Value << 0.65;
    y << YAML::Key << "free_thresh" << YAML::Value << 0.196;
    y << YAML::Key << "mode" << YAML::Value << "scale";
    y << YAML::Key << "frame_id" << YAML::Value << "map";
    y << YAML::Key << "format_version" << YAML::Value << kManifestVersion;
    y << YAML::EndMap;
    files[kTexturePng] = std::move(png);
    files[kTextureYaml] = toBytes(std::string(y.c_str()) + "\n");
  }
  files[kFeatureFile] = encodeFeatureFile(features);
  {
    std::ostringstream bt(std::ios::binary);
    if (!elevation.write(bt))
      throw MapIoError(join(directory, kElevationFile), "OctoMap serialisation failed");
    files[kElevationFile] = toBytes(bt.str());
  }

  // Every file under its temporary name first, then renamed; the manifest last.
  for (const auto& kv : files)
    writeTemp(join(directory, kv.first) + ".tmp", kv.second, join(directory, kv.first));
  for (const auto& kv : files)
    renameInto(join(directory, kv.first) + ".tmp", join(directory, kv.first));

  YAML::Emitter m;
  m << YAML::BeginMap;
  m << YAML::Key << "format_version" << YAML::Value << kManifestVersion;
  m << YAML::Key << "frame_id" << YAML::Value << "map";
  m << YAML::Key << "cells" << YAML::Value << features.size();
  m << YAML::Key << "texture_tiles" << YAML::Value << texture.tileCount();
  m << YAML::Key << "elevation_leaves" << YAML::Value << elevation.leafCount();
  m << YAML::Key << "files" << YAML::Value << YAML::BeginMap;
  for (const auto& kv : files)
  {
    m << YAML::Key << kv.first << YAML::Value << YAML::Flow << YAML::BeginMap;
    m << YAML::Key << "bytes" << YAML::Value << kv.second.size();
    m << YAML::Key << "crc32" << YAML::Value << hex32(crc32(kv.second.data(), kv.second.size()));
    m << YAML::EndMap;
  }
  m << YAML::EndMap;
  // Written last: a manifest cut short lacks it.
  m << YAML::Key << "complete" << YAML::Value << true;
  m << YAML::EndMap;
  writeFileAtomically(join(directory, kManifestFile), toBytes(std::string(m.c_str()) + "\n"));
}

std::string loadMapDirectory(const std::string& directory, TextureMap* texture, FeatureMap* features,
                             ElevationMap* elevation)
{
  const std::string manifest_path = join(directory, kManifestFile);
  std::map<std::string, std::vector<std::uint8_t>> files;
  try
  {
    const std::vector<std::uint8_t> mbytes = readFile(manifest_path);
    const YAML::Node manifest = YAML::Load(std::string(mbytes.begin(), mbytes.end()));
    if (!manifest.IsMap() || !manifest["format_version"] || !manifest["files"] || !manifest["files"].IsMap())
      throw MapIoError(manifest_path, "not a map manifest (format_version, files missing)");
    if (!manifest["complete"] || !manifest["complete"].as<bool>())
      throw MapIoError(manifest_path, "incomplete (no 'complete: true' at its end): truncated");
    const int version = manifest["format_version"].as<int>();
    if (version != kManifestVersion)
      throw MapIoError(manifest_path, "format version " + std::to_string(version) + ", this build reads version " +
                                          std::to_string(kManifestVersion));
    for (const auto& kv : manifest["files"])
    {
      const std::string name = kv.first.as<std::string>();
      if (name.find('/') != std::string::npos)
        throw MapIoError(manifest_path, "file name '" + name + "' outside the directory");
      const std::string path = join(directory, name);
      std::vector<std::uint8_t> bytes = readFile(path);
      const std::uint64_t size = kv.second["bytes"].as<std::uint64_t>();
      const std::string crc = kv.second["crc32"].as<std::string>();
      if (bytes.size() != size)
        throw MapIoError(path, std::to_string(bytes.size()) + " bytes, the manifest says " + std::to_string(size) +
                                   ": truncated or replaced");
      if (hex32(crc32(bytes.data(), bytes.size())) != crc)
        throw MapIoError(path, "checksum differs from the manifest's: corrupted");
      files[name] = std::move(bytes);
    }
  }
  catch (const YAML::Exception& e)
  {
    throw MapIoError(manifest_path, std::string("unreadable: ") + e.what());
  }

  // Parse everything into new maps; the caller's are replaced only at the end.
  std::string summary;
  std::unique_ptr<FeatureMap> new_features;
  if (features != nullptr)
  {
    if (files.count(kFeatureFile) == 0)
      throw MapIoError(join(directory, kFeatureFile), "missing from the manifest");
    new_features = std::make_unique<FeatureMap>(features->params());
    decodeFeatureFile(files[kFeatureFile], join(directory, kFeatureFile), new_features.get());
    summary += std::to_string(new_features->size()) + " feature cells";
  }
  std::unique_ptr<TextureMap> new_texture;
  if (texture != nullptr)
  {
    TextureMapParams params = texture->params();
    if (files.count(kTextureYaml) != 0)
    {
      const std::string ypath = join(directory, kTextureYaml);
      if (files.count(kTexturePng) == 0)
        throw MapIoError(join(directory, kTexturePng), "missing from the manifest");
      Eigen::Vector2d origin;
      try
      {
        const YAML::Node y = YAML::Load(std::string(files[kTextureYaml].begin(), files[kTextureYaml].end()));
        params.resolution_m_per_px = y["resolution"].as<double>();
        origin = Eigen::Vector2d(y["origin"][0].as<double>(), y["origin"][1].as<double>());
        if (y["image"].as<std::string>() != kTexturePng)
          throw MapIoError(ypath, "image is not " + std::string(kTexturePng));
        params.validate();
      }
      catch (const YAML::Exception& e)
      {
        throw MapIoError(ypath, std::string("unreadable: ") + e.what());
      }
      catch (const std::invalid_argument& e)
      {
        throw MapIoError(ypath, e.what());
      }
      const std::string ppath = join(directory, kTexturePng);
      const cv::Mat bgra = cv::imdecode(files[kTexturePng], cv::IMREAD_UNCHANGED);
      if (bgra.empty() || bgra.type() != CV_8UC4)
        throw MapIoError(ppath, "not an 8-bit RGBA PNG");
      cv::Mat rgba;
      cv::cvtColor(bgra, rgba, cv::COLOR_BGRA2RGBA);
      new_texture = std::make_unique<TextureMap>(params);
      try
      {
        new_texture->setMosaic(rgba, origin);
      }
      catch (const std::invalid_argument& e)
      {
        throw MapIoError(ppath, e.what());
      }
      summary += (summary.empty() ? "" : ", ") + std::to_string(new_texture->tileCount()) + " texture tiles";
    }
    else
    {
      new_texture = std::make_unique<TextureMap>(params);
      summary += (summary.empty() ? "" : ", ") + std::string("no texture");
    }
  }
  std::unique_ptr<ElevationMap> new_elevation;
  if (elevation != nullptr)
  {
    const std::string path = join(directory, kElevationFile);
    if (files.count(kElevationFile) == 0)
      throw MapIoError(path, "missing from the manifest");
    new_elevation = std::make_unique<ElevationMap>(elevation->params());
    std::istringstream in(std::string(files[kElevationFile].begin(), files[kElevationFile].end()), std::ios::binary);
    try
    {
      new_elevation->read(in);
    }
    catch (const std::runtime_error& e)
    {
      throw MapIoError(path, e.what());
    }
    summary += (summary.empty() ? "" : ", ") + std::to_string(new_elevation->leafCount()) + " elevation leaves";
  }
  if (new_features)
    *features = std::move(*new_features);
  if (new_texture)
    *texture = std::move(*new_texture);
  if (new_elevation)
    *elevation = std::move(*new_elevation);
  return summary;
}

}  // namespace visual_map
