#include "visual_map/params.h"

#include <stdexcept>

#include "ardrone_common/validation.h"

namespace visual_map
{
void declareParams(ardrone_common::ParamSchema& s, ExtractorNodeParams& p)
{
  s.add("extractor/detector", p.detector).oneOf({"SIFT", "ORB", "AKAZE"}).doc("detector and descriptor");
  s.add("extractor/max_keypoints", p.extractor.max_keypoints)
      .min(1)
      .doc("keypoint budget per frame (the strongest kept)");
  s.add("extractor/sift_contrast_threshold", p.extractor.sift_contrast_threshold)
      .above(0.0)
      .doc("SIFT contrastThreshold");
  s.add("extractor/sift_contrast_reference_pixels", p.extractor.sift_contrast_reference_pixels)
      .min(0)
      .unit("pixels")
      .doc("frame size the SIFT threshold is for; smaller frames scale it by sqrt(pixels / this); 0 = off");
  s.add("extractor/orb_fast_threshold", p.extractor.orb_fast_threshold)
      .range(1, 255)
      .unit("grey levels")
      .doc("ORB FAST");
  s.add("extractor/akaze_threshold", p.extractor.akaze_threshold).above(0.0).doc("AKAZE detector threshold");
  s.add("extractor/mask_border_px", p.extractor.mask_border_px)
      .min(0)
      .unit("px")
      .doc("ignore keypoints this close to the border");
  s.add("extractor/mask_file", p.mask_file).doc("region-of-interest mask image (non-zero = use), '' = none");
  // The mapper's sections of the same file.
  s.ignore("mapper").ignore("texture").ignore("features").ignore("elevation");
}

void ExtractorNodeParams::validate()
{
  extractor.type = detectorTypeFromString(detector);
  extractor.validate();
}

void declareParams(ardrone_common::ParamSchema& s, MapperNodeParams& p)
{
  s.add("mapper/map_frame", p.map_frame).doc("fixed frame of the maps");
  s.add("mapper/mapping", p.mapping).doc("update the maps from the start");
  s.add("mapper/map_dir", p.map_dir).doc("map directory loaded at start, '' = none");
  s.add("mapper/save_dir", p.save_dir).doc("default directory of save and save_on_exit");
  s.add("mapper/save_on_exit", p.save_on_exit).doc("save the maps to save_dir at shutdown");
  s.add("mapper/pose_frame", p.pose_frame).doc("'' = tf of the sensor; else this frame's pose times the mount");
  s.add("mapper/base_frame", p.base_frame).doc("frame the sensor mounts are given in (with pose_frame)");
  s.add("mapper/tf_timeout_s", p.tf_timeout_s).unit("s").range(0.0, 2.0).doc("wait for the pose at a stamp");
  s.add("mapper/publish_period_s", p.publish_period_s).unit("s").above(0.0).doc("period of the display topics");
  s.add("mapper/snapshot_period_s", p.snapshot_period_s).unit("s").above(0.0).doc("full feature snapshot period");
  s.add("mapper/texture_image_max_px", p.texture_image_max_px).range(64, 16384).unit("px").doc("texture image edge");
  s.add("mapper/texture_cloud_step_m", p.texture_cloud_step_m).unit("m").above(0.0).doc("texture cloud spacing");

  s.add("texture/resolution_m_per_px", p.texture.resolution_m_per_px).unit("m/px").above(0.0).doc("eq. 7");
  s.add("texture/tile_size_px", p.texture.tile_size_px).range(16, 4096).unit("px").doc("canvas tile edge");
  s.add("texture/overlap", p.texture_overlap).oneOf({"overwrite", "first", "feather"}).doc("overlap policy");
  s.add("texture/max_tilt_rad", p.texture.max_tilt_rad).unit("rad").above(0.0).below(1.5707963).doc("tilt limit");
  s.add("texture/min_altitude_m", p.texture.min_altitude_m).unit("m").min(0.0).doc("camera height limit");
  s.add("texture/max_altitude_m", p.texture.max_altitude_m).unit("m").above(0.0).doc("camera height limit");
  s.add("texture/min_contrast", p.texture.min_contrast).min(0.0).unit("grey levels").doc("blank-frame limit");
  s.add("texture/min_sharpness", p.texture.min_sharpness).min(0.0).doc("Laplacian variance blur limit, 0 = off");
  s.add("texture/floor_z_m", p.texture.floor_z_m).unit("m").doc("floor height in map");

  s.add("features/cell_size_m", p.features.cell_size_m).unit("m").above(0.0).doc("eq. 9 cell edge");
  s.add("features/policy", p.feature_policy).oneOf({"keep_first", "keep_strongest"}).doc("eq. 10 or strongest");
  s.add("features/index_block_cells", p.features.index_block_cells).min(1).unit("cells").doc("index block edge");

  s.add("elevation/resolution_m", p.elevation.resolution_m).unit("m").above(0.0).doc("OcTree voxel edge");
  s.add("elevation/prob_hit", p.elevation.prob_hit).above(0.5).below(1.0).doc("hit probability");
  s.add("elevation/prob_miss", p.elevation.prob_miss).above(0.0).below(0.5).doc("miss probability");
  s.add("elevation/clamp_min", p.elevation.clamp_min).above(0.0).below(0.5).doc("clamping");
  s.add("elevation/clamp_max", p.elevation.clamp_max).above(0.5).below(1.0).doc("clamping");
  s.add("elevation/cone_rings", p.elevation.cone_rings).min(0).doc("rings of rays sampling the cone");
  s.add("elevation/rays_per_ring", p.elevation.rays_per_ring).min(3).doc("rays per ring");
  s.ignore("extractor");  // the feature_extractor's section of the same file
}

void MapperNodeParams::validate()
{
  ardrone_common::requireFrameId("mapper/map_frame", map_frame);
  ardrone_common::requireFrameId("mapper/base_frame", base_frame);
  if (!pose_frame.empty())
    ardrone_common::requireFrameId("mapper/pose_frame", pose_frame);
  texture.overlap = overlapPolicyFromString(texture_overlap);
  features.policy = cellPolicyFromString(feature_policy);
  features.floor_z_m = texture.floor_z_m;
  texture.validate();
  features.validate();
  elevation.validate();
  if (save_on_exit && save_dir.empty())
    throw std::invalid_argument("mapper/save_on_exit needs mapper/save_dir");
}

}  // namespace visual_map
