#include "visual_map/ros/conversions.h"

#include <cstring>
#include <stdexcept>

#include <tf2_eigen/tf2_eigen.h>
#include <boost/make_shared.hpp>

namespace visual_map
{
namespace ros_conversions
{
PinholeCamera cameraFromMsg(const sensor_msgs::CameraInfo& info)
{
  if (!info.distortion_model.empty() && info.distortion_model != "plumb_bob" && info.distortion_model != "none")
    throw std::invalid_argument("distortion model '" + info.distortion_model + "' is not plumb_bob");
  if (info.D.size() > 5)
    throw std::invalid_argument("more than 5 distortion coefficients");
  CameraIntrinsics in;
  in.fx = info.K[0];
  in.fy = info.K[4];
  in.cx = info.K[2];
  in.cy = info.K[5];
  for (std::size_t i = 0; i < info.D.size(); ++i)
    in.distortion[i] = info.D[i];
  in.width_px = static_cast<int>(info.width);
  in.height_px = static_cast<int>(info.height);
  return PinholeCamera(in);  // validates
}

ardrone_msgs::FrameFeaturesPtr toMsg(const FrameFeatureSet& features, const std_msgs::Header& header, int width_px,
                                     int height_px)
{
  auto m = boost::make_shared<ardrone_msgs::FrameFeatures>();
  m->header = header;
  m->image_width = static_cast<uint32_t>(width_px);
  m->image_height = static_cast<uint32_t>(height_px);
  m->descriptor_type = toString(features.type);
  m->descriptor_format =
      features.binary() ? ardrone_msgs::FrameFeatures::FORMAT_BINARY : ardrone_msgs::FrameFeatures::FORMAT_FLOAT32;
  m->descriptor_length = static_cast<uint32_t>(features.descriptors.cols);
  const std::size_t n = features.keypoints.size();
  m->x.reserve(n);
  m->y.reserve(n);
  m->size.reserve(n);
  m->angle.reserve(n);
  m->response.reserve(n);
  m->octave.reserve(n);
  for (const cv::KeyPoint& k : features.keypoints)
  {
    m->x.push_back(k.pt.x);
    m->y.push_back(k.pt.y);
    m->size.push_back(k.size);
    m->angle.push_back(k.angle);
    m->response.push_back(k.response);
    m->octave.push_back(k.octave);
  }
  // Row-major; float32 stored in the host's order, which is little-endian on every supported target.
  const cv::Mat d = features.descriptors.isContinuous() ? features.descriptors : features.descriptors.clone();
  m->descriptor_data.resize(d.total() * d.elemSize());
  if (!m->descriptor_data.empty())
    std::memcpy(m->descriptor_data.data(), d.data, m->descriptor_data.size());
  return m;
}

bool fromMsg(const ardrone_msgs::FrameFeatures& msg, FrameFeatureSet* features, DescriptorLayout* layout,
             std::string* why)
{
  const std::size_t n = msg.x.size();
  if (msg.y.size() != n || msg.size.size() != n || msg.angle.size() != n || msg.response.size() != n ||
      msg.octave.size() != n)
  {
    *why = "keypoint arrays of different lengths";
    return false;
  }
  if (msg.descriptor_format != ardrone_msgs::FrameFeatures::FORMAT_FLOAT32 &&
      msg.descriptor_format != ardrone_msgs::FrameFeatures::FORMAT_BINARY)
  {
    *why = "unknown descriptor_format " + std::to_string(msg.descriptor_format);
    return false;
  }
  const bool binary = msg.descriptor_format == ardrone_msgs::FrameFeatures::FORMAT_BINARY;
  const std::size_t elem = binary ? 1 : 4;
  if (msg.descriptor_length == 0 || msg.descriptor_length > 4096 ||
      msg.descriptor_data.size() != n * msg.descriptor_length * elem)
  {
    *why = "descriptor_data holds " + std::to_string(msg.descriptor_data.size()) + " bytes, expected " +
           std::to_string(n) + " x " + std::to_string(msg.descriptor_length) + " x " + std::to_string(elem);
    return false;
  }
  try
  {
    features->type = detectorTypeFromString(msg.descriptor_type);
  }
  catch (const std::invalid_argument&)
  {
    // Another extractor: keep the layout by name, compare by format.
    features->type = binary ? DetectorType::kOrb : DetectorType::kSift;
  }
  layout->type = msg.descriptor_type;
  layout->cv_type = binary ? CV_8U : CV_32F;
  layout->length = static_cast<int>(msg.descriptor_length);
  features->keypoints.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    features->keypoints[i] =
        cv::KeyPoint(msg.x[i], msg.y[i], msg.size[i], msg.angle[i], msg.response[i], msg.octave[i]);
  features->descriptors = cv::Mat(static_cast<int>(n), layout->length, layout->cv_type);
  if (n > 0)
    std::memcpy(features->descriptors.data, msg.descriptor_data.data(), msg.descriptor_data.size());
  return true;
}

ardrone_msgs::FeatureCellsPtr toMsg(const FeatureMap& map, const std::vector<std::size_t>* indices,
                                    const std_msgs::Header& header)
{
  auto m = boost::make_shared<ardrone_msgs::FeatureCells>();
  m->header = header;
  m->cell_size = map.params().cell_size_m;
  const DescriptorLayout& layout = map.layout();
  m->descriptor_type = layout.type;
  m->descriptor_format =
      layout.cv_type == CV_8U ? ardrone_msgs::FeatureCells::FORMAT_BINARY : ardrone_msgs::FeatureCells::FORMAT_FLOAT32;
  m->descriptor_length = static_cast<uint32_t>(layout.set() ? layout.length : 0);
  const std::size_t n = indices ? indices->size() : map.size();
  const std::size_t row_bytes =
      layout.set() ? static_cast<std::size_t>(layout.length) * (layout.cv_type == CV_8U ? 1 : 4) : 0;
  m->cell_x.reserve(n);
  m->cell_y.reserve(n);
  m->x.reserve(n);
  m->y.reserve(n);
  m->response.reserve(n);
  m->descriptor_data.resize(n * row_bytes);
  for (std::size_t k = 0; k < n; ++k)
  {
    const FeatureCell& c = map.cell(indices ? (*indices)[k] : k);
    m->cell_x.push_back(c.cell.x());
    m->cell_y.push_back(c.cell.y());
    m->x.push_back(static_cast<float>(c.p_world_m.x()));
    m->y.push_back(static_cast<float>(c.p_world_m.y()));
    m->response.push_back(c.response);
    if (row_bytes > 0)
      std::memcpy(m->descriptor_data.data() + k * row_bytes, c.descriptor.ptr(0), row_bytes);
  }
  return m;
}

Eigen::Isometry3d toIsometry(const geometry_msgs::Transform& t)
{
  return tf2::transformToEigen(t);
}

}  // namespace ros_conversions
}  // namespace visual_map
