#include "ardrone_sim/world.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "yaml_reader.h"

namespace ardrone_sim
{
namespace fs = std::filesystem;

namespace
{
// Largest floor image accepted (pixels): 400 Mpx would be 1.2 GB of RGB.
constexpr double kMaxFloorPixels = 400e6;

void refuseUnknown(const detail::YamlReader& reader, const std::string& context)
{
  const std::vector<std::string> unknown = reader.unknownKeys();
  if (!unknown.empty())
  {
    throw WorldError(context + ": unknown key '" + unknown.front() + "'");
  }
}

FloorTexture makeFloor(const cv::Mat& image_rgb, double resolution, const Eigen::Vector2d& origin,
                       const std::string& context)
{
  if (image_rgb.empty() || image_rgb.type() != CV_8UC3)
  {
    throw WorldError(context + ": the floor image must be a non-empty 8-bit RGB image");
  }
  if (!std::isfinite(resolution) || resolution <= 0.0 || resolution > 1.0)
  {
    throw WorldError(context + ": key 'floor.resolution' = " + std::to_string(resolution) +
                     " must be a resolution in m/px in (0, 1]");
  }
  if (!origin.allFinite())
  {
    throw WorldError(context + ": key 'floor.origin' must be finite");
  }
  FloorTexture floor;
  floor.image_rgb = image_rgb;
  floor.canvas.resolution_m_per_px = resolution;
  floor.canvas.origin_m = origin;
  floor.canvas.width_px = image_rgb.cols;
  floor.canvas.height_px = image_rgb.rows;
  try
  {
    floor.canvas.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw WorldError(context + ": " + e.what());
  }
  return floor;
}
}  // namespace

bool Obstacle::containsXy(double x, double y) const
{
  return std::abs(x - x_m) <= 0.5 * size_x_m && std::abs(y - y_m) <= 0.5 * size_y_m;
}

double World::groundHeight(double x, double y) const
{
  double h = 0.0;
  for (const Obstacle& o : obstacles)
  {
    if (o.containsXy(x, y))
    {
      h = std::max(h, o.height_m);
    }
  }
  return h;
}

namespace
{
// A relative floor image: next to the world YAML, else where the build generates the shipped floors
// (ARDRONE_SIM_FLOOR_DIRS, ':'-separated: the devel space, then the install space), so that generated images
// stay out of the source tree. Returns the path next to the YAML when none exists (for the message).
fs::path generatedFloorPath(const fs::path& yaml_dir, const std::string& image_name)
{
  const fs::path beside = yaml_dir / image_name;
  if (fs::is_regular_file(beside))
  {
    return beside;
  }
#ifdef ARDRONE_SIM_FLOOR_DIRS
  const std::string dirs = ARDRONE_SIM_FLOOR_DIRS;
  std::string::size_type start = 0;
  while (start <= dirs.size())
  {
    const std::string::size_type end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / image_name;
    if (end > start && fs::is_regular_file(candidate))
    {
      return candidate;
    }
    start = end + 1;
  }
#endif
  return beside;
}
}  // namespace

World makeWorld(const cv::Mat& image_rgb, double resolution_m_per_px, const Eigen::Vector2d& origin_m,
                std::vector<Obstacle> obstacles)
{
  World world;
  world.source = "built in code";
  world.floor = makeFloor(image_rgb, resolution_m_per_px, origin_m, "world (built in code)");
  world.obstacles = std::move(obstacles);
  return world;
}

World loadWorld(const std::string& yaml_path)
{
  const std::string context = "world file '" + yaml_path + "'";
  if (!fs::is_regular_file(yaml_path))
  {
    throw WorldError(context + ": no such file");
  }
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(yaml_path);
  }
  catch (const YAML::Exception& e)
  {
    throw WorldError(context + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap())
  {
    throw WorldError(context + ": the document must be a map with the key 'floor'");
  }

  World world;
  world.source = yaml_path;
  try
  {
    detail::YamlReader doc(root, context);
    const detail::YamlReader floor = doc.child("floor", true);
    const std::string image_name = floor.getString("image");
    const double resolution = floor.getDouble("resolution");
    const std::vector<double> origin = floor.getDoubles("origin", 2);
    if (resolution <= 0.0 || resolution > 1.0)
    {
      floor.fail("resolution", "= " + std::to_string(resolution) + " must be a resolution in m/px in (0, 1]");
    }
    fs::path image_path(image_name);
    if (image_path.is_relative())
    {
      image_path = generatedFloorPath(fs::path(yaml_path).parent_path(), image_name);
    }
    const YAML::Node obstacles = doc.raw("obstacles");
    if (obstacles && !obstacles.IsNull())
    {
      if (!obstacles.IsSequence())
      {
        doc.fail("obstacles", "must be a list of {x, y, size_x, size_y, height}");
      }
      for (std::size_t i = 0; i < obstacles.size(); ++i)
      {
        const std::string item = "obstacles[" + std::to_string(i) + "]";
        if (!obstacles[i].IsMap())
        {
          doc.fail(item, "must be a map {x, y, size_x, size_y, height}");
        }
        detail::YamlReader box(obstacles[i], context, item + ".");
        Obstacle o;
        o.x_m = box.getDouble("x");
        o.y_m = box.getDouble("y");
        o.size_x_m = box.getDouble("size_x");
        o.size_y_m = box.getDouble("size_y");
        o.height_m = box.getDouble("height");
        for (const char* key : {"size_x", "size_y", "height"})
        {
          if (box.getDouble(key) <= 0.0)
          {
            box.fail(key, "must be > 0 m");
          }
        }
        refuseUnknown(box, context);
        world.obstacles.push_back(o);
      }
    }

    const detail::YamlReader landmarks = doc.child("landmarks");
    for (const std::string& name : landmarks.keys())
    {
      const std::vector<double> xy = landmarks.getDoubles(name, 2);
      world.landmarks[name] = Eigen::Vector2d(xy[0], xy[1]);
    }
    refuseUnknown(doc, context);

    if (!fs::is_regular_file(image_path))
    {
      floor.fail("image", "names '" + image_path.string() +
                              "', which does not exist (the shipped floors are generated into the devel space by the "
                              "ardrone_sim_worlds "
                              "target)");
    }
    cv::Mat bgr;
    try
    {
      bgr = cv::imread(image_path.string(), cv::IMREAD_COLOR);
    }
    catch (const cv::Exception& e)
    {
      floor.fail("image", "names '" + image_path.string() + "', which could not be decoded: " + e.what());
    }
    if (bgr.empty())
    {
      floor.fail("image", "names '" + image_path.string() + "', which is not a readable image");
    }
    if (static_cast<double>(bgr.total()) > kMaxFloorPixels)
    {
      floor.fail("image", "names an image of " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                              " px, more than the 400 Mpx accepted");
    }
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    world.floor = makeFloor(rgb, resolution, Eigen::Vector2d(origin[0], origin[1]), context);
    world.floor.image_path = image_path.string();
  }
  catch (const WorldError&)
  {
    throw;
  }
  catch (const std::runtime_error& e)
  {
    throw WorldError(e.what());
  }
  return world;
}

}  // namespace ardrone_sim
