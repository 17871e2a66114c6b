#ifndef VISUAL_MAP_PARAMS_H
#define VISUAL_MAP_PARAMS_H

#include <string>

#include "ardrone_common/param_schema.h"
#include "visual_map/elevation_map.h"
#include "visual_map/feature_extractor.h"
#include "visual_map/feature_map.h"
#include "visual_map/texture_map.h"

namespace visual_map
{
// Configuration of the feature_extractor node (config/visual_map.yaml, section extractor/).
struct ExtractorNodeParams
{
  std::string detector = "SIFT";  // SIFT, ORB or AKAZE
  std::string mask_file;          // 8-bit image, non-zero = use; "" = whole image
  ExtractorParams extractor;

  // Resolves the strings into `extractor` and validates; throws std::invalid_argument naming the key.
  void validate();
};

// Configuration of the mapper node (config/visual_map.yaml, sections mapper/, texture/, features/,
// elevation/).
struct MapperNodeParams
{
  std::string map_frame = "map";
  bool mapping = true;                 // map from the start (false: wait for /visual_map/set_mapping)
  std::string map_dir;                 // map directory loaded at start; "" = start empty
  std::string save_dir;                // default directory of /visual_map/save and of save_on_exit
  bool save_on_exit = false;           // write the maps to save_dir at shutdown
  double tf_timeout_s = 0.2;           // wait for the pose at a frame's stamp at most this long
  double publish_period_s = 1.0;       // texture, clouds, markers and diagnostics
  double snapshot_period_s = 5.0;      // latched full feature-cell snapshot, at most this often
  int texture_image_max_px = 2048;     // /visual_map/texture is downscaled to this edge
  double texture_cloud_step_m = 0.02;  // spacing of /visual_map/texture_cloud points
  std::string texture_overlap = "overwrite";
  std::string feature_policy = "keep_first";
  TextureMapParams texture;
  FeatureMapParams features;
  ElevationParams elevation;

  void validate();
};

// The keys of each node, with units, ranges and meaning (bound to the fields of `p`). Both nodes
// load the whole of config/visual_map.yaml and ignore the other node's sections.
void declareParams(ardrone_common::ParamSchema& s, ExtractorNodeParams& p);
void declareParams(ardrone_common::ParamSchema& s, MapperNodeParams& p);

}  // namespace visual_map

#endif  // VISUAL_MAP_PARAMS_H
