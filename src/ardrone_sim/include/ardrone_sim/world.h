#ifndef ARDRONE_SIM_WORLD_H
#define ARDRONE_SIM_WORLD_H

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "visual_map/floor_geometry.h"

namespace ardrone_sim
{
// A world file that cannot be used: the message names the file and the key.
class WorldError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

// A box standing on the floor, axis-aligned, centred at (x_m, y_m), from z = 0 to height_m.
struct Obstacle
{
  double x_m = 0.0;
  double y_m = 0.0;
  double size_x_m = 0.0;
  double size_y_m = 0.0;
  double height_m = 0.0;

  bool containsXy(double x, double y) const;
};

// The floor texture on the plane z = 0 of the world, in map_server's convention (the world
// YAML's `floor`): `canvas` holds the resolution (m/px) and the world position of the image's
// lower-left corner; image row 0 is the far (+y) edge. `image_rgb` is CV_8UC3 in R, G, B order.
struct FloorTexture
{
  cv::Mat image_rgb;
  visual_map::Canvas canvas;
  std::string image_path;
};

// A simulator world: the floor, boxes for the sonar and the cameras, named landmarks (m).
struct World
{
  std::string source;  // the file it came from, or a description
  FloorTexture floor;
  std::vector<Obstacle> obstacles;
  std::map<std::string, Eigen::Vector2d> landmarks;

  // Height of the surface at (x, y): the top of the tallest box containing the point, else 0.
  double groundHeight(double x, double y) const;
};

// Loads a world YAML (docs/ARCHITECTURE.md):
//   floor: {image: FILE, resolution: M_PER_PX, origin: [X, Y]}   # image relative to the YAML
//   obstacles: [{x, y, size_x, size_y, height}, ...]              # optional
//   landmarks: {NAME: [X, Y], ...}                                 # optional
// Throws WorldError naming the file and the key for a missing file, unreadable image, bad or
// missing value, or an unknown key.
World loadWorld(const std::string& yaml_path);

// A world built in code (tests, benchmarks): a floor image (RGB) with the given resolution and
// lower-left origin. Throws WorldError on an empty image or a bad resolution.
World makeWorld(const cv::Mat& image_rgb, double resolution_m_per_px, const Eigen::Vector2d& origin_m,
                std::vector<Obstacle> obstacles = {});

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_WORLD_H
