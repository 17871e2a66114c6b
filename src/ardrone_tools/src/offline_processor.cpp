#include "ardrone_tools/offline_processor.h"

#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <limits>
#include <memory>
#include <mutex>
#include <queue>
#include <sstream>
#include <thread>
#include <vector>

#include <ardrone_msgs/FeatureCells.h>
#include <ardrone_msgs/FrameFeatures.h>
#include <ardrone_msgs/LocalizationResult.h>
#include <cv_bridge/cv_bridge.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <sensor_msgs/image_encodings.h>
#include <std_msgs/String.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <yaml-cpp/yaml.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "ardrone_common/param_schema.h"
#include "ardrone_ekf/config_yaml.h"
#include "ardrone_ekf/estimator.h"
#include "ardrone_ekf/ros/conversions.h"
#include "ardrone_tools/ros/offline_metrics.h"
#include "localizer/localizer.h"
#include "localizer/map_correction.h"
#include "localizer/ros/conversions.h"
#include "localizer/ros/param_reader.h"
#include "visual_map/camera_model.h"
#include "visual_map/elevation_map.h"
#include "visual_map/feature_extractor.h"
#include "visual_map/feature_map.h"
#include "visual_map/map_io.h"
#include "visual_map/params.h"
#include "visual_map/ros/conversions.h"
#include "visual_map/texture_map.h"

namespace ardrone_tools
{
namespace fs = std::filesystem;

namespace
{
constexpr char kImu[] = "/ardrone/imu";
constexpr char kVelocity[] = "/ardrone/velocity";
constexpr char kSonar[] = "/ardrone/sonar";
constexpr char kImage[] = "/ardrone/bottom/image_raw";
constexpr char kCameraInfo[] = "/ardrone/bottom/camera_info";
constexpr char kTruth[] = "/ground_truth/odometry";
constexpr char kStatus[] = "/autopilot/status";
// The topics read, as indices (per-topic state in arrays, no string per message).
enum Topic : int
{
  kTopicImage,
  kTopicCameraInfo,
  kTopicImu,
  kTopicVelocity,
  kTopicSonar,
  kTopicTruth,
  kTopicStatus,
  kTopics
};
constexpr const char* kTopicNames[kTopics] = {kImage, kCameraInfo, kImu, kVelocity, kSonar, kTruth, kStatus};

int topicOf(const std::string& name)
{
  for (int i = 0; i < kTopics; ++i)
    if (name == kTopicNames[i])
      return i;
  return kTopics;
}

// CPU time of the calling thread (s): what each stage costs, whatever the machine's load.
double threadCpuS()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Adds the calling thread's CPU time spent in its scope to *total.
class CpuScope
{
public:
  explicit CpuScope(double* total) : total_(total), t0_(threadCpuS()) {}
  ~CpuScope()
  {
    *total_ += threadCpuS() - t0_;
  }
  CpuScope(const CpuScope&) = delete;
  CpuScope& operator=(const CpuScope&) = delete;

private:
  double* total_;
  double t0_;
};

// One frame's extraction, done by a worker: the features, already through the nodes' message conversions
// (the extractor's FrameFeatures, read back by the localizer and by the mapper), and the RGB image for the
// texture map. Everything here depends on the image alone, so it is done ahead of the sequential estimator.
struct Extraction
{
  visual_map::ExtractStatus status = visual_map::ExtractStatus::kOk;
  std::size_t keypoints = 0;
  int width_px = 0;  // FrameFeatures' image size
  int height_px = 0;
  bool frame_ok = false;  // localizer::fromMsg
  std::string frame_why;
  localizer::Frame frame;
  bool features_ok = false;  // visual_map's fromMsg, as the mapper reads its own message
  std::string features_why;
  visual_map::FrameFeatureSet features;
  visual_map::DescriptorLayout layout;
  cv::Mat rgb;
  bool rgb_ok = false;
  std::string error;
  double cpu_s = 0.0;          // the worker's CPU time on this frame
  double convert_cpu_s = 0.0;  // of which the message conversions and the RGB image (not in --extract-only)
};

// What the workers make of a frame besides its features: the localizer's frame, the mapper's feature set and
// the texture map's RGB image (each only when that consumer runs).
struct Conversions
{
  bool localizer = true;
  bool mapper = true;
};

// A fixed pool of workers, each with its own extractor (OpenCV's detectors are not shared between threads).
class ExtractorPool
{
public:
  ExtractorPool(int threads, const visual_map::ExtractorParams& params, const cv::Mat& mask, Conversions convert)
      : convert_(convert)
  {
    for (int i = 0; i < threads; ++i)
    {
      auto extractor = std::make_shared<visual_map::FeatureExtractor>(params);
      if (!mask.empty())
        extractor->setMask(mask);
      workers_.emplace_back([this, extractor] { run(*extractor); });
    }
  }
  ~ExtractorPool()
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    for (std::thread& t : workers_)
      t.join();
  }
  std::shared_future<Extraction> submit(const sensor_msgs::ImageConstPtr& image)
  {
    const Conversions convert = convert_;
    auto job = std::make_shared<std::packaged_task<Extraction(visual_map::FeatureExtractor&)>>(
        [image, convert](visual_map::FeatureExtractor& ex) { return extract(ex, image, convert); });
    std::shared_future<Extraction> f = job->get_future().share();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      jobs_.push_back(job);
    }
    cv_.notify_one();
    return f;
  }

private:
  static Extraction extract(visual_map::FeatureExtractor& ex, const sensor_msgs::ImageConstPtr& msg,
                            Conversions convert)
  {
    Extraction out;
    CpuScope cpu(&out.cpu_s);
    cv_bridge::CvImageConstPtr image;
    try
    {
      image = cv_bridge::toCvShare(msg);
    }
    catch (const cv_bridge::Exception& e)
    {
      out.status = visual_map::ExtractStatus::kBadEncoding;
      out.error = e.what();
      return out;
    }
    const bool bgr = msg->encoding == sensor_msgs::image_encodings::BGR8;
    visual_map::FrameFeatureSet features;
    out.status = ex.extract(image->image, &features, bgr);
    out.keypoints = features.keypoints.size();
    if (!(convert.localizer || convert.mapper) || out.status != visual_map::ExtractStatus::kOk)
      return out;
    CpuScope convert_cpu(&out.convert_cpu_s);
    if (convert.mapper && bgr)
    {
      cv::cvtColor(image->image, out.rgb, cv::COLOR_BGR2RGB);
      out.rgb_ok = true;
    }
    else if (convert.mapper && (msg->encoding == sensor_msgs::image_encodings::RGB8 ||
                                msg->encoding == sensor_msgs::image_encodings::MONO8))
    {
      out.rgb = image->image;  // shares the message's buffer, which the job holds
      out.rgb_ok = true;
    }
    out.width_px = out.rgb.cols > 0 ? out.rgb.cols : static_cast<int>(msg->width);
    out.height_px = out.rgb.rows > 0 ? out.rgb.rows : static_cast<int>(msg->height);
    const ardrone_msgs::FrameFeaturesPtr fmsg =
        visual_map::ros_conversions::toMsg(features, msg->header, out.width_px, out.height_px);
    if (convert.localizer)
      out.frame_ok = localizer::fromMsg(*fmsg, &out.frame, &out.frame_why);
    if (convert.mapper)
      out.features_ok = visual_map::ros_conversions::fromMsg(*fmsg, &out.features, &out.layout, &out.features_why);
    return out;
  }
  void run(visual_map::FeatureExtractor& ex)
  {
    for (;;)
    {
      std::shared_ptr<std::packaged_task<Extraction(visual_map::FeatureExtractor&)>> job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
        if (jobs_.empty())
          return;
        job = jobs_.front();
        jobs_.pop_front();
      }
      (*job)(ex);
    }
  }
  Conversions convert_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::shared_ptr<std::packaged_task<Extraction(visual_map::FeatureExtractor&)>>> jobs_;
  bool stop_ = false;
  std::vector<std::thread> workers_;
};

// A single thread running posted work strictly in the order it was posted (the texture and elevation maps,
// writing the estimates bag): off the estimator's critical path, and as deterministic as running it inline.
// Work is handed over in batches of kBatch items (one lock and one wake-up per batch, not per message); at
// most `capacity` items wait; post() blocks beyond that. The first exception is rethrown by finish().
class OrderedSink
{
public:
  static constexpr std::size_t kBatch = 64;
  explicit OrderedSink(std::size_t capacity)
      : capacity_batches_(std::max<std::size_t>(1, capacity / kBatch)), thread_([this] { run(); })
  {
    batch_.reserve(kBatch);
  }
  ~OrderedSink()
  {
    try
    {
      finish();
    }
    catch (...)
    {
    }
  }
  OrderedSink(const OrderedSink&) = delete;
  OrderedSink& operator=(const OrderedSink&) = delete;
  void post(std::function<void()> work)
  {
    batch_.push_back(std::move(work));
    if (batch_.size() >= kBatch)
      flush();
  }
  // Runs what is queued, stops the thread, rethrows the first failure.
  void finish()
  {
    flush();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    not_empty_.notify_all();
    if (thread_.joinable())
      thread_.join();
    if (error_)
    {
      std::exception_ptr e = error_;
      error_ = nullptr;
      std::rethrow_exception(e);
    }
  }
  double cpuS() const
  {
    return cpu_s_;  // read after finish()
  }

private:
  void flush()
  {
    if (batch_.empty())
      return;
    std::vector<std::function<void()>> next;
    next.reserve(kBatch);
    std::swap(next, batch_);
    {
      std::unique_lock<std::mutex> lock(mutex_);
      not_full_.wait(lock, [this] { return queue_.size() < capacity_batches_; });
      queue_.push_back(std::move(next));
    }
    not_empty_.notify_one();
  }
  void run()
  {
    for (;;)
    {
      std::vector<std::function<void()>> work;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        not_empty_.wait(lock, [this] { return stop_ || !queue_.empty(); });
        if (queue_.empty())
          break;
        work = std::move(queue_.front());
        queue_.pop_front();
      }
      not_full_.notify_one();
      for (std::function<void()>& w : work)
      {
        if (error_)
          break;  // drain without running: the run fails anyway
        try
        {
          w();
        }
        catch (...)
        {
          error_ = std::current_exception();
        }
      }
    }
    cpu_s_ = threadCpuS();
  }
  std::size_t capacity_batches_;
  std::vector<std::function<void()>> batch_;  // the poster's, not yet handed over
  std::mutex mutex_;
  std::condition_variable not_empty_;
  std::condition_variable not_full_;
  std::deque<std::vector<std::function<void()>>> queue_;
  bool stop_ = false;
  std::exception_ptr error_;
  double cpu_s_ = 0.0;
  std::thread thread_;
};

// A message read from the bag, waiting in the reorder buffer.
struct Pending
{
  double stamp_s = 0.0;
  std::uint64_t order = 0;  // read order: ties keep the bag's order
  int topic = kTopics;
  ros::Time bag_time;
  sensor_msgs::ImuConstPtr imu;
  geometry_msgs::TwistWithCovarianceStampedConstPtr velocity;
  sensor_msgs::RangeConstPtr sonar;
  sensor_msgs::ImageConstPtr image;
  sensor_msgs::CameraInfoConstPtr info;
  nav_msgs::OdometryConstPtr truth;
  std_msgs::StringConstPtr status;
  std::shared_future<Extraction> extraction;
};

struct Later
{
  bool operator()(const std::shared_ptr<Pending>& a, const std::shared_ptr<Pending>& b) const
  {
    return a->stamp_s != b->stamp_s ? a->stamp_s > b->stamp_s : a->order > b->order;
  }
};

Eigen::Isometry3d mountFromYaml(const YAML::Node& frames, const std::string& name, bool* found)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  *found = false;
  const YAML::Node f = frames[name];
  if (!f || !f["xyz"] || !f["xyzw"])
    return T;
  const std::vector<double> xyz = f["xyz"].as<std::vector<double>>();
  const std::vector<double> q = f["xyzw"].as<std::vector<double>>();
  if (xyz.size() != 3 || q.size() != 4)
    throw OfflineError(kExitUsage, "frames.yaml: frames/" + name + " needs xyz [3] and xyzw [4]");
  T.translation() << xyz[0], xyz[1], xyz[2];
  T.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
  *found = true;
  return T;
}

double yawOf(const geometry_msgs::Quaternion& q)
{
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

std::string jsonNumber(double v)
{
  if (!std::isfinite(v))
    return "null";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string formatDuration(double s)
{
  char buf[32];
  const int64_t t = std::llround(std::max(0.0, s));
  std::snprintf(buf, sizeof(buf), "%dm%02ds", static_cast<int>(t / 60), static_cast<int>(t % 60));
  return buf;
}

// The localizer's covariance from the odometry the EKF publishes at this state (as the node sees it).
Eigen::Matrix3d covarianceOf(const ardrone_ekf::FilterState& s, const Eigen::Matrix3d& gyro_cov, bool* ok)
{
  Eigen::Matrix3d cov;
  *ok = localizer::covarianceFromOdometry(ardrone_ekf::toOdometry(s, "map", "base_link", gyro_cov), &cov);
  return cov;
}

}  // namespace

std::string OfflineSummary::json() const
{
  std::ostringstream j;
  auto counts = [&j](const std::map<std::string, std::uint64_t>& m)
  {
    j << "{";
    bool first = true;
    for (const auto& kv : m)
    {
      j << (first ? "" : ", ") << "\"" << kv.first << "\": " << kv.second;
      first = false;
    }
    j << "}";
  };
  j << "{\n  \"localization\": " << (localization ? "true" : "false")
    << ",\n  \"mapping\": " << (mapping ? "true" : "false") << ",\n  \"messages\": " << messages
    << ",\n  \"out_of_order_dropped\": ";
  counts(out_of_order);
  j << ",\n  \"frames\": " << frames << ",\n  \"frames_refused\": " << frames_refused
    << ",\n  \"keypoints\": " << keypoints << ",\n  \"texture_frames\": " << texture_frames
    << ",\n  \"feature_frames\": " << feature_frames << ",\n  \"sonar_used\": " << sonar_used
    << ",\n  \"mapper_skipped\": ";
  counts(skipped);
  j << ",\n  \"localizer_frames\": " << localizer_frames << ",\n  \"fixes\": " << fixes
    << ",\n  \"fixes_fused\": " << fixes_fused << ",\n  \"odometry\": " << odometry << ",\n  \"cells\": " << cells
    << ",\n  \"tiles\": " << tiles << ",\n  \"mapping_off_at_s\": " << jsonNumber(mapping_off_at_s)
    << ",\n  \"first_stamp_s\": " << jsonNumber(first_stamp_s) << ",\n  \"last_stamp_s\": " << jsonNumber(last_stamp_s)
    << ",\n  \"ground_truth\": " << (has_truth ? "true" : "false") << "\n}\n";
  return j.str();
}

OfflineSummary runOffline(const OfflineOptions& o, std::ostream& log)
{
  OfflineSummary sum;
  const auto wall0 = std::chrono::steady_clock::now();
  if (o.bag.empty() || o.out_dir.empty())
    throw OfflineError(kExitUsage, "--bag and --out are required");
  if (!(o.reorder_window_s >= 0.0))
    throw OfflineError(kExitUsage, "--reorder-window must be >= 0 s");
  if (o.rounds < 1 || o.mapping_rounds < 0)
    throw OfflineError(kExitUsage, "--rounds must be >= 1 and --mapping-rounds >= 0");
  std::error_code ec;
  if (!fs::is_regular_file(o.bag, ec))
    throw OfflineError(kExitNoBag, "bag '" + o.bag + "' does not exist or is not a file");

  // Configuration: the nodes' YAMLs through the nodes' own schemas.
  const std::string cfg = o.config_dir.empty() ? std::string(".") : o.config_dir;
  ardrone_ekf::EkfConfig ekf_cfg;
  visual_map::ExtractorNodeParams ex_params;
  visual_map::MapperNodeParams map_params;
  localizer::LocalizerConfig loc_cfg;
  YAML::Node frames;
  try
  {
    std::vector<std::string> unknown;
    ekf_cfg = ardrone_ekf::loadConfigYaml(cfg + "/ekf.yaml", &unknown);
    for (const std::string& k : unknown)
      log << "offline_process: ekf.yaml: unknown key '" << k << "' ignored\n";
    {
      ardrone_common::ParamSchema s("feature_extractor parameters");
      visual_map::declareParams(s, ex_params);
      for (const std::string& k : s.readFile(cfg + "/visual_map.yaml"))
        log << "offline_process: visual_map.yaml: unknown key '" << k << "' ignored\n";
      ex_params.validate();
    }
    {
      ardrone_common::ParamSchema s("visual_map parameters");
      visual_map::declareParams(s, map_params);
      s.readFile(cfg + "/visual_map.yaml");
      map_params.validate();
    }
    {
      std::string mode = localizer::toString(loc_cfg.core.mode);
      ardrone_common::ParamSchema s("localizer parameters");
      localizer::declareParams(s, loc_cfg.core, mode);
      localizer::declareParams(s, loc_cfg.node);
      for (const std::string& k : s.readFile(cfg + "/localizer.yaml"))
        log << "offline_process: localizer.yaml: unknown key '" << k << "' ignored\n";
      if (!o.localizer_mode.empty())
        mode = o.localizer_mode;
      if (!localizer::parseMode(mode, &loc_cfg.core.mode))
        throw OfflineError(kExitUsage, "localizer mode '" + mode + "' is neither paper nor refined");
      loc_cfg.core.validate();
      loc_cfg.node.validate();
    }
    frames = YAML::LoadFile(cfg + "/frames.yaml")["frames"];
  }
  catch (const OfflineError&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    throw OfflineError(kExitUsage, std::string("configuration in '") + cfg + "': " + e.what());
  }
  ekf_cfg.node.localization = o.localization;
  // As the launch files do: localization off runs no localizer at all, and with mapping off too the camera
  // pipeline does not run (dead reckoning: the frames are not even read).
  const bool mapping_on = o.mapping && map_params.mapping;
  const bool camera_needed = o.extract_only || o.localization || mapping_on;
  sum.localization = o.localization && !o.extract_only;
  sum.mapping = mapping_on && !o.extract_only;

  cv::Mat mask;
  if (!ex_params.mask_file.empty())
  {
    mask = cv::imread(ex_params.mask_file, cv::IMREAD_GRAYSCALE);
    if (mask.empty())
      throw OfflineError(kExitUsage, "mask_file '" + ex_params.mask_file + "' cannot be read as an image");
  }
  bool have_cam_mount = false;
  bool have_sonar_mount = false;
  const Eigen::Isometry3d T_base_camera_yaml = mountFromYaml(frames, "bottom_camera", &have_cam_mount);
  const Eigen::Isometry3d T_base_sonar = mountFromYaml(frames, "sonar_link", &have_sonar_mount);
  const Eigen::Isometry3d T_base_camera = have_cam_mount ? T_base_camera_yaml : visual_map::defaultBottomCameraMount();

  // The bag.
  rosbag::Bag bag;
  try
  {
    bag.open(o.bag, rosbag::bagmode::Read);
  }
  catch (const rosbag::BagException& e)
  {
    throw OfflineError(kExitCorruptBag, "bag '" + o.bag + "' cannot be read (truncated, unindexed or not a bag: " +
                                            "'rosbag reindex' repairs an unclosed one): " + e.what());
  }
  std::uint64_t total_frames = 0;
  try
  {
    rosbag::View images(bag, rosbag::TopicQuery(kImage));
    total_frames = camera_needed ? images.size() : 0;
    if (camera_needed && total_frames == 0)
      throw OfflineError(kExitNoImages, "bag '" + o.bag + "' has no " + kImage +
                                            " messages: nothing to map or localize (record it with images:=true)");
    if (camera_needed && !o.extract_only)
    {
      rosbag::View info(bag, rosbag::TopicQuery(kCameraInfo));
      if (info.size() == 0)
        throw OfflineError(kExitNoImages, "bag '" + o.bag + "' has no " + kCameraInfo + ": the frames cannot be cast");
    }
  }
  catch (const rosbag::BagException& e)
  {
    throw OfflineError(kExitCorruptBag, "bag '" + o.bag + "' is corrupt: " + e.what());
  }

  // The EKF's initial pose: given, else the first ground truth (the simulator's EKF starts at the true
  // take-off pose), else ekf.yaml's.
  std::array<double, 4> initial = ekf_cfg.ekf.initial_pose;
  if (o.has_initial_pose)
    initial = o.initial_pose;
  else
  {
    try
    {
      rosbag::View truth(bag, rosbag::TopicQuery(kTruth));
      for (const rosbag::MessageInstance& m : truth)
      {
        const nav_msgs::OdometryConstPtr t = m.instantiate<nav_msgs::Odometry>();
        if (t)
        {
          initial = {t->pose.pose.position.x, t->pose.pose.position.y, t->pose.pose.position.z,
                     yawOf(t->pose.pose.orientation)};
          break;
        }
      }
    }
    catch (const std::exception& e)
    {
      throw OfflineError(kExitCorruptBag, "bag '" + o.bag + "': ground truth unreadable: " + e.what());
    }
  }
  ekf_cfg.ekf.initial_pose = initial;

  std::unique_ptr<ardrone_ekf::Estimator> ekf;
  std::unique_ptr<localizer::Localizer> loc;
  try
  {
    ardrone_ekf::EkfParams p = ekf_cfg.ekf;
    p.fuse_pose = ekf_cfg.ekf.fuse_pose && ekf_cfg.node.localization;
    ekf = std::make_unique<ardrone_ekf::Estimator>(p);
    if (o.localization)
      loc = std::make_unique<localizer::Localizer>(loc_cfg.core);
  }
  catch (const std::exception& e)
  {
    throw OfflineError(kExitUsage, std::string("configuration: ") + e.what());
  }
  if (have_sonar_mount)
    ekf->setSonarMount(T_base_sonar.translation(), Eigen::Quaterniond(T_base_sonar.linear()));

  visual_map::TextureMap texture(map_params.texture);
  visual_map::FeatureMap features(map_params.features);
  visual_map::ElevationMap elevation(map_params.elevation);
  localizer::FeatureMap loc_map;
  if (!o.map_dir.empty())
  {
    try
    {
      log << "offline_process: loaded " << o.map_dir << ": "
          << visual_map::loadMapDirectory(o.map_dir, &texture, &features, &elevation) << "\n";
    }
    catch (const std::exception& e)
    {
      throw OfflineError(kExitUsage, std::string("--map: ") + e.what());
    }
    std_msgs::Header h;
    h.frame_id = map_params.map_frame;
    std::string why;
    if (o.localization && features.size() > 0 &&
        !localizer::mergeCells(*visual_map::ros_conversions::toMsg(features, nullptr, h), &loc_map, &why))
      throw OfflineError(kExitUsage, "--map: feature cells refused by the localizer: " + why);
  }
  bool mapping = mapping_on;

  // The estimates bag, only when asked for (the metrics are computed here, below): written in the output
  // directory, beside the run_summary.json that round_errors reads, and moved to --output-bag at the end.
  fs::create_directories(o.out_dir, ec);
  if (ec)
    throw OfflineError(kExitOutput, "cannot create '" + o.out_dir + "': " + ec.message());
  const std::string tag = std::to_string(getpid());
  const std::string est_bag_path = o.out_dir + "/.estimates-" + tag + ".bag";
  const bool write_bag = !o.output_bag.empty() && !o.extract_only;
  rosbag::Bag out;
  if (write_bag)
  {
    try
    {
      out.open(est_bag_path, rosbag::bagmode::Write);
      out.setCompression(rosbag::compression::LZ4);
    }
    catch (const rosbag::BagException& e)
    {
      throw OfflineError(kExitOutput, "cannot write '" + est_bag_path + "': " + e.what());
    }
  }
  auto cleanup_bag = [&]()
  {
    if (out.isOpen())
      out.close();
    if (write_bag)
      fs::remove(est_bag_path, ec);
  };

  unsigned hw = std::thread::hardware_concurrency();
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, hw));
  cv::setNumThreads(1);  // our own pool uses the cores; OpenCV's inside each worker would oversubscribe them
  const std::size_t lookahead = 24;  // frames read and submitted ahead of the estimator

  // State of the processing (as the nodes hold it).
  Eigen::Matrix3d gyro_cov =
      Eigen::Matrix3d::Identity() * ekf_cfg.ekf.gyro_noise_radps * ekf_cfg.ekf.gyro_noise_radps * 200.0;
  std::shared_ptr<const visual_map::PinholeCamera> camera;
  bool have_intrinsics = false;
  visual_map::CameraIntrinsics intrinsics;
  double last_published_s = -1.0;
  double next_publish_s = -1.0;
  std::array<double, kTopics> last_stamp;  // per topic, of the last message processed
  last_stamp.fill(-std::numeric_limits<double>::infinity());
  int status_total = 0;
  const bool tty = o.progress && isatty(STDERR_FILENO);
  auto last_progress = std::chrono::steady_clock::now();
  // The sink thread's counters (merged into the summary once it is finished) and the estimator's CPU time
  // per stage.
  std::uint64_t sink_texture_frames = 0;
  std::uint64_t sink_sonar_used = 0;
  std::map<std::string, std::uint64_t> sink_skipped;
  std::map<std::string, double> cpu;
  double* cpu_read = &cpu["read"];
  double* cpu_ekf = &cpu["ekf"];
  double* cpu_localizer = &cpu["localizer"];
  double* cpu_features = &cpu["feature_map"];
  double* cpu_post = &cpu["post"];
  // The series round_errors would read from the estimates bag, for metrics.json (round_metrics.h).
  RunSeries series;
  // The estimates bag's topics, alive as long as the sink that writes them.
  const std::string out_odometry = "/ardrone_ekf/odometry", out_pose = "/localizer/pose",
                    out_result = "/localizer/result", out_truth = kTruth, out_status = kStatus;
  OrderedSink sink(1024);
  auto stopSink = [&sink]()
  {
    try
    {
      sink.finish();
    }
    catch (const std::exception&)
    {
    }
  };

  // The estimates bag is written by the sink, in the order of the calls. The topic is one of the out_*
  // strings above, passed by address (no copy per message): a pointer cannot be taken of a temporary, so a
  // topic that would not outlive the sink does not compile.
  auto write = [&](const std::string* topic, double stamp_s, auto msg)
  {
    if (!write_bag)
      return;
    CpuScope c(cpu_post);
    ros::Time t;
    t.fromSec(std::max(stamp_s, 1e-6));
    sink.post([&out, topic, t, m = std::move(msg)] { out.write(*topic, t, m); });
  };

  auto publishOdometry = [&]()
  {
    if (!ekf->started())
      return;
    const double t = ekf->latest().stamp_s;
    if (t <= last_published_s)
      return;
    if (ekf_cfg.node.publish_rate_hz > 0.0)
    {
      if (next_publish_s < 0.0)
        next_publish_s = t;
      if (t < next_publish_s)
        return;
      next_publish_s +=
          std::ceil((t - next_publish_s + 1e-12) * ekf_cfg.node.publish_rate_hz) / ekf_cfg.node.publish_rate_hz;
      if (next_publish_s <= t)
        next_publish_s = t + 1.0 / ekf_cfg.node.publish_rate_hz;
    }
    last_published_s = t;
    nav_msgs::Odometry odom;
    {
      CpuScope c(cpu_ekf);
      odom = ardrone_ekf::toOdometry(ekf->stateAt(t), ekf_cfg.node.map_frame, ekf_cfg.node.base_frame, gyro_cov);
    }
    recordEstimate(&series, odom);
    write(&out_odometry, t, std::move(odom));
    ++sum.odometry;
  };
  auto poseAt = [&](double stamp_s, const Eigen::Isometry3d& T_base_sensor, Eigen::Isometry3d* T,
                    ardrone_ekf::FilterState* state) -> bool
  {
    if (!ekf->started())
      return false;
    *state = ekf->stateAt(stamp_s);
    *T = ardrone_ekf::toIsometry(*state) * T_base_sensor;
    return T->matrix().allFinite();
  };

  bool stop_reading = false;  // --stop-after-rounds reached
  // --diagnostics: plain CSV for measuring the map's and the fixes' errors against the truth.
  std::ofstream diag_frames, diag_truth;
  if (!o.diagnostics_dir.empty())
  {
    fs::create_directories(o.diagnostics_dir, ec);
    diag_frames.open(o.diagnostics_dir + "/frames.csv");
    diag_truth.open(o.diagnostics_dir + "/truth.csv");
    diag_frames.precision(10);
    diag_truth.precision(10);
    diag_frames << "stamp,est_x,est_y,est_z,est_roll,est_pitch,est_yaw,cov_xx,cov_yy,cov_tt,status,matches,inliers,"
                   "fix_x,fix_y,fix_yaw,yaw_corrected,fix_cov_xx,fix_cov_yy,fix_cov_tt,inlier_cell_stamp_min,"
                   "inlier_cell_stamp_max,loop_closure,optimized\n";
    diag_truth << "stamp,x,y,z,roll,pitch,yaw\n";
  }
  // The localizer on a frame, against the cells mapped from the earlier frames; a fix is fused at once.
  auto localizeFrame =
      [&](const Extraction& x, const sensor_msgs::Image& img, bool have_pose, const ardrone_ekf::FilterState& state)
  {
    const double stamp = img.header.stamp.toSec();
    ++sum.localizer_frames;
    localizer::LocalizationOutcome lo;
    localizer::PoseEstimate estimate;
    {
      CpuScope c(cpu_localizer);
      if (!x.frame_ok)
      {
        lo.status = localizer::Status::kBadFrame;
        lo.message = x.frame_why;
      }
      else if (have_intrinsics && (x.width_px != intrinsics.width_px || x.height_px != intrinsics.height_px))
      {
        lo.status = localizer::Status::kBadFrame;
        lo.message = "frame size differs from camera_info";
      }
      else if (!have_intrinsics)
        lo = loc->process(x.frame, estimate, loc_map);
      else if (!have_pose)
      {
        lo.status = localizer::Status::kBadPose;
        lo.message = "no EKF pose at the frame's stamp";
      }
      else
      {
        estimate.p_map_base_m = state.position();
        const Eigen::Quaterniond q = state.orientation();
        double roll = 0.0, pitch = 0.0, yaw = 0.0;
        tf2::Matrix3x3(tf2::Quaternion(q.x(), q.y(), q.z(), q.w())).getRPY(roll, pitch, yaw);
        estimate.roll_rad = roll;
        estimate.pitch_rad = pitch;
        estimate.yaw_rad = yaw;
        bool ok = false;
        const Eigen::Matrix3d cov = covarianceOf(state, gyro_cov, &ok);
        if (ok)
          estimate.covariance = cov;
        else
        {
          const double sxy = loc_cfg.node.default_sigma_xy_m, syaw = loc_cfg.node.default_sigma_yaw_rad;
          estimate.covariance = Eigen::Vector3d(sxy * sxy, sxy * sxy, syaw * syaw).asDiagonal();
        }
        lo = loc->process(x.frame, estimate, &loc_map);  // with the map correction, when on
      }
    }
    if (diag_frames.is_open())
    {
      double smin = std::numeric_limits<double>::quiet_NaN(), smax = smin;
      for (std::size_t i = 0; i < lo.pair_map_row.size() && i < lo.inlier.size(); ++i)
      {
        if (!lo.inlier[i] || lo.status != localizer::Status::kFix)
          continue;
        const double st = loc_map.stamp(static_cast<std::size_t>(lo.pair_map_row[i]));
        if (!(st >= smin))
          smin = std::isnan(smin) ? st : std::min(smin, st);
        if (!(st <= smax))
          smax = std::isnan(smax) ? st : std::max(smax, st);
      }
      const Eigen::Matrix3d& C = estimate.covariance;
      diag_frames << stamp << ',' << estimate.p_map_base_m.x() << ',' << estimate.p_map_base_m.y() << ','
                  << estimate.p_map_base_m.z() << ',' << estimate.roll_rad << ',' << estimate.pitch_rad << ','
                  << estimate.yaw_rad << ',' << C(0, 0) << ',' << C(1, 1) << ',' << C(2, 2) << ','
                  << static_cast<int>(lo.status) << ',' << lo.matches << ',' << lo.inliers << ',' << lo.corrected.x_m
                  << ',' << lo.corrected.y_m << ',' << lo.corrected.yaw_rad << ',' << (lo.yaw_corrected ? 1 : 0) << ','
                  << lo.covariance(0, 0) << ',' << lo.covariance(1, 1) << ',' << lo.covariance(2, 2) << ',' << smin
                  << ',' << smax << ',' << (lo.correction.loop ? 1 : 0) << ',' << (lo.correction.optimized ? 1 : 0)
                  << '\n';
    }
    if (lo.correction.refused)
      log << "offline_process: map correction at " << stamp << " s refused: a cell would move "
          << lo.correction.max_cell_move_m << " m\n";
    if (lo.correction.optimized)
      log << "offline_process: map correction at " << stamp << " s: " << lo.correction.cells_moved
          << " cells re-cast, largest move " << lo.correction.max_cell_move_m << " m, chi2 "
          << lo.correction.chi2_before << " -> " << lo.correction.chi2_after << "\n";
    if (lo.fix() && have_intrinsics && have_pose)
    {
      ++sum.fixes;
      geometry_msgs::PoseWithCovarianceStamped pose =
          localizer::toPoseMsg(lo, estimate, img.header.stamp, loc_cfg.node.map_frame);
      if (pose.header.frame_id == ekf_cfg.node.map_frame)
      {
        CpuScope c(cpu_ekf);
        const ardrone_ekf::ProcessResult r = ekf->process(ardrone_ekf::fromMsg(pose));
        if (r.status == ardrone_ekf::Status::kApplied || r.status == ardrone_ekf::Status::kReanchored)
          ++sum.fixes_fused;
      }
      recordFix(&series, pose);
      write(&out_pose, stamp, std::move(pose));
    }
    ardrone_msgs::LocalizationResult result =
        localizer::toResultMsg(lo, loc_cfg.core.mode, img.header.stamp, loc_cfg.node.map_frame, 0.0);
    recordResult(&series, result);
    write(&out_result, stamp, std::move(result));
  };

  auto processFrame = [&](Pending& p)
  {
    const Extraction& x = p.extraction.get();
    cpu["extraction"] += x.cpu_s;
    cpu["extraction_conversions"] += x.convert_cpu_s;
    ++sum.frames;
    if (x.status != visual_map::ExtractStatus::kOk)
    {
      ++sum.frames_refused;
      return;
    }
    sum.keypoints += x.keypoints;
    if (o.extract_only)
      return;
    const sensor_msgs::ImageConstPtr image = p.image;
    const sensor_msgs::Image& img = *image;
    const double stamp = img.header.stamp.toSec();
    Eigen::Isometry3d T_map_camera;
    ardrone_ekf::FilterState state;
    bool have_pose = false;
    {
      CpuScope c(cpu_ekf);
      have_pose = poseAt(stamp, T_base_camera, &T_map_camera, &state);
    }

    if (o.localization)
      localizeFrame(x, img, have_pose, state);

    // The maps (the mapper node's checks and order).
    if (!mapping)
      return;
    auto skip = [&](const std::string& reason) { ++sum.skipped[reason]; };
    if (!camera)
      return skip("no_camera_info");
    if (camera->intrinsics().width_px != static_cast<int>(img.width) ||
        camera->intrinsics().height_px != static_cast<int>(img.height))
      return skip("camera_info_size_mismatch");
    if (!have_pose)
      return skip("no_pose");
    if (!x.rgb_ok)
      skip("bad_encoding");
    else
    {
      // The texture map on the sink thread; the frame's message stays alive with it (rgb may share its buffer).
      std::shared_ptr<const visual_map::PinholeCamera> cam = camera;
      sink.post(
          [&texture, &sink_skipped, &sink_texture_frames, image, rgb = x.rgb, cam, T_map_camera]
          {
            const visual_map::FrameSkip s = texture.insert(rgb, *cam, T_map_camera);
            if (s != visual_map::FrameSkip::kNone)
              ++sink_skipped[std::string("texture_") + visual_map::toString(s)];
            else
              ++sink_texture_frames;
          });
    }
    if (!x.features_ok)
      return skip("bad_message");
    CpuScope c(cpu_features);
    const Eigen::Vector3d axis = T_map_camera.linear().col(2);
    const double tilt = std::acos(std::clamp(-axis.z() / axis.norm(), -1.0, 1.0));
    const double altitude = T_map_camera.translation().z() - map_params.texture.floor_z_m;
    if (tilt > map_params.texture.max_tilt_rad)
      return skip("features_tilt");
    if (altitude < map_params.texture.min_altitude_m || altitude > map_params.texture.max_altitude_m)
      return skip("features_altitude");
    std::vector<std::size_t> changed;
    try
    {
      changed = features.update(
          visual_map::castToFloor(*camera, T_map_camera, x.features, map_params.features.floor_z_m), x.layout);
    }
    catch (const std::invalid_argument&)
    {
      return skip("descriptor_mismatch");
    }
    ++sum.feature_frames;
    if (o.localization && !changed.empty())
    {
      std_msgs::Header h;
      h.stamp = img.header.stamp;
      h.frame_id = map_params.map_frame;
      std::string why;
      if (!localizer::mergeCells(*visual_map::ros_conversions::toMsg(features, &changed, h), &loc_map, &why))
        skip("cells_refused_by_localizer");
    }
  };

  auto process = [&](Pending& p)
  {
    if (p.image)
      return processFrame(p);
    if (o.extract_only)
      return;
    if (p.imu)
    {
      ardrone_ekf::ImuMeasurement imu;
      ardrone_ekf::AccelMeasurement accel;
      CpuScope scope(cpu_ekf);
      ardrone_ekf::fromMsg(*p.imu, &imu, &accel);
      const auto& c = p.imu->angular_velocity_covariance;
      bool known = c[0] != -1.0 && std::any_of(c.begin(), c.end(), [](double v) { return v != 0.0; });
      if (known)
        for (int i = 0; i < 9; ++i)
          gyro_cov(i / 3, i % 3) = c[i];
      ekf->process(imu);
      ekf->process(accel);
    }
    else if (p.velocity)
    {
      {
        CpuScope c(cpu_ekf);
        ekf->process(ardrone_ekf::fromMsg(*p.velocity));
      }
      publishOdometry();
    }
    else if (p.sonar)
    {
      Eigen::Isometry3d T;
      {
        CpuScope c(cpu_ekf);
        ekf->process(ardrone_ekf::fromMsg(*p.sonar));
        if (!mapping)
          return;
        ardrone_ekf::FilterState s;
        if (!poseAt(p.stamp_s, T_base_sonar, &T, &s))
        {
          ++sum.skipped["sonar_no_pose"];
          return;
        }
      }
      // The elevation map on the sink thread.
      sink.post(
          [&elevation, &sink_skipped, &sink_sonar_used, T, sonar = p.sonar]
          {
            const visual_map::RangeSkip r =
                elevation.insertRange(T, sonar->range, sonar->field_of_view, sonar->min_range, sonar->max_range);
            if (r != visual_map::RangeSkip::kNone)
              ++sink_skipped[std::string("sonar_") + visual_map::toString(r)];
            else
              ++sink_sonar_used;
          });
    }
    else if (p.info)
    {
      try
      {
        camera = std::make_shared<const visual_map::PinholeCamera>(visual_map::ros_conversions::cameraFromMsg(*p.info));
      }
      catch (const std::invalid_argument&)
      {
        ++sum.skipped["camera_info_refused"];
      }
      visual_map::CameraIntrinsics in;
      std::string why;
      if (o.localization && localizer::fromMsg(*p.info, &in, &why) &&
          !(have_intrinsics && in.fx == intrinsics.fx && in.fy == intrinsics.fy && in.cx == intrinsics.cx &&
            in.cy == intrinsics.cy && in.distortion == intrinsics.distortion && in.width_px == intrinsics.width_px &&
            in.height_px == intrinsics.height_px) &&
          loc->setCamera(in, T_base_camera, &why))
      {
        intrinsics = in;
        have_intrinsics = true;
      }
    }
    else if (p.truth)
    {
      sum.has_truth = true;
      recordTruth(&series, *p.truth);
      if (diag_truth.is_open())
      {
        const auto& q = p.truth->pose.pose.orientation;
        double roll = 0.0, pitch = 0.0, yaw = 0.0;
        tf2::Matrix3x3(tf2::Quaternion(q.x, q.y, q.z, q.w)).getRPY(roll, pitch, yaw);
        const auto& tp = p.truth->pose.pose.position;
        diag_truth << p.truth->header.stamp.toSec() << ',' << tp.x << ',' << tp.y << ',' << tp.z << ',' << roll << ','
                   << pitch << ',' << yaw << '\n';
      }
      write(&out_truth, p.stamp_s, p.truth);
    }
    else if (p.status)
    {
      recordStatus(&series, p.stamp_s, *p.status);
      write(&out_status, p.stamp_s, p.status);
      // mapping_rounds' rule on round_errors' round boundaries: round r ends once target k > r * M / rounds.
      std::int64_t k = 0, m = 0;
      if (parseTarget(p.status->data, &k, &m) && m > 0)
      {
        status_total = static_cast<int>(m);
        if (o.stop_after_rounds > 0 && k > static_cast<double>(o.stop_after_rounds) * m / o.rounds)
          stop_reading = true;
        if (mapping && o.mapping_rounds > 0 && o.mapping_rounds < o.rounds &&
            k > static_cast<double>(o.mapping_rounds) * m / o.rounds)
        {
          mapping = false;
          sum.mapping_off_at_s = p.stamp_s;
          log << "offline_process: mapping off after " << o.mapping_rounds << " round(s) (target " << k << "/" << m
              << "): " << features.size() << " cells\n";
          if (loc && loc->mapCorrector() != nullptr)
            log << "offline_process: map correction: " << loc->mapCorrector()->nodes() << " frames, "
                << loc->mapCorrector()->loopEdges() << " loop closures, " << loc->mapCorrector()->optimizations()
                << " optimizations\n";
        }
      }
    }
  };

  // The reading loop: messages in stamp order through a reorder window; frames extracted ahead.
  std::priority_queue<std::shared_ptr<Pending>, std::vector<std::shared_ptr<Pending>>, Later> buffer;
  std::size_t images_pending = 0;
  double last_emitted = -std::numeric_limits<double>::infinity();
  double newest_bag_time = -std::numeric_limits<double>::infinity();
  std::uint64_t order = 0;
  std::vector<std::string> topics;
  if (camera_needed)
    topics = {kImage, kCameraInfo};
  if (!o.extract_only)
    topics.insert(topics.end(), {kImu, kVelocity, kSonar, kTruth, kStatus});
  try
  {
    Conversions convert;
    convert.localizer = o.localization && !o.extract_only;
    convert.mapper = mapping_on && !o.extract_only;
    ExtractorPool pool(camera_needed ? threads : 0, ex_params.extractor, mask, convert);
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    auto it = view.begin();
    // Read-ahead (extraction submitted as frames are read), decoupled from the reorder rule below so that
    // which messages are dropped depends on the bag only, not on the pool size.
    std::deque<std::shared_ptr<Pending>> ahead;
    auto fill = [&]()
    {
      CpuScope c(cpu_read);
      while (it != view.end() && !stop_reading && (ahead.empty() || images_pending < lookahead))
      {
        const rosbag::MessageInstance& m = *it;
        auto p = std::make_shared<Pending>();
        p->topic = topicOf(m.getTopic());
        p->bag_time = m.getTime();
        p->order = order++;
        bool ok = true;
        if (p->topic == kTopicImage && (p->image = m.instantiate<sensor_msgs::Image>()))
          p->stamp_s = p->image->header.stamp.toSec();
        else if (p->topic == kTopicImu && (p->imu = m.instantiate<sensor_msgs::Imu>()))
          p->stamp_s = p->imu->header.stamp.toSec();
        else if (p->topic == kTopicVelocity &&
                 (p->velocity = m.instantiate<geometry_msgs::TwistWithCovarianceStamped>()))
          p->stamp_s = p->velocity->header.stamp.toSec();
        else if (p->topic == kTopicSonar && (p->sonar = m.instantiate<sensor_msgs::Range>()))
          p->stamp_s = p->sonar->header.stamp.toSec();
        else if (p->topic == kTopicCameraInfo && (p->info = m.instantiate<sensor_msgs::CameraInfo>()))
          p->stamp_s = p->info->header.stamp.toSec();
        else if (p->topic == kTopicTruth && (p->truth = m.instantiate<nav_msgs::Odometry>()))
          p->stamp_s = p->truth->header.stamp.toSec();
        else if (p->topic == kTopicStatus && (p->status = m.instantiate<std_msgs::String>()))
          p->stamp_s = p->bag_time.toSec();
        else
          ok = false;
        ++it;
        ++sum.messages;
        if (!ok)
        {
          ++sum.skipped[std::string("wrong_type_") + (p->topic < kTopics ? kTopicNames[p->topic] : "?")];
          continue;
        }
        // A camera_info without a stamp applies from the start.
        if (p->info && p->info->header.stamp.isZero())
          p->stamp_s = -std::numeric_limits<double>::infinity();
        if (p->image)
        {
          p->extraction = pool.submit(p->image);
          ++images_pending;
        }
        ahead.push_back(p);
      }
    };
    auto emit = [&](const std::shared_ptr<Pending>& p)
    {
      if (p->image)
        --images_pending;
      // Out of order: older than what this topic (or, across topics, the stream) has already delivered.
      if (p->stamp_s < last_emitted - 1e-9 || p->stamp_s < last_stamp[p->topic])
      {
        ++sum.out_of_order[kTopicNames[p->topic]];
        if (p->image)
          p->extraction.wait();
        return;
      }
      last_stamp[p->topic] = p->stamp_s;
      if (std::isfinite(p->stamp_s))
      {
        if (last_emitted == -std::numeric_limits<double>::infinity())
          sum.first_stamp_s = p->stamp_s;
        last_emitted = p->stamp_s;
        sum.last_stamp_s = p->stamp_s;
      }
      process(*p);
      if (tty && p->image)
      {
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last_progress).count() > 0.5 || sum.frames == total_frames)
        {
          last_progress = now;
          const double el = std::chrono::duration<double>(now - wall0).count();
          const double rate = el > 0.0 ? sum.frames / el : 0.0;
          const double eta = rate > 0.0 ? (total_frames - std::min(total_frames, sum.frames)) / rate : 0.0;
          std::fprintf(stderr, "\rframes %lu/%lu  %5.1f%%  %6.1f frames/s  ETA %s   ",
                       static_cast<unsigned long>(sum.frames), static_cast<unsigned long>(total_frames),  // NOLINT
                       100.0 * sum.frames / std::max<std::uint64_t>(1, total_frames), rate,
                       formatDuration(eta).c_str());
          std::fflush(stderr);
        }
      }
    };
    // Reorder rule: a message leaves the buffer once one read after it is reorder_window_s newer (bag time).
    for (;;)
    {
      fill();
      if (ahead.empty())
        break;
      std::shared_ptr<Pending> p = ahead.front();
      ahead.pop_front();
      newest_bag_time = std::max(newest_bag_time, p->bag_time.toSec());
      buffer.push(p);
      while (!buffer.empty() && buffer.top()->stamp_s <= newest_bag_time - o.reorder_window_s)
      {
        std::shared_ptr<Pending> q = buffer.top();
        buffer.pop();
        emit(q);
      }
    }
    while (!buffer.empty())
    {
      std::shared_ptr<Pending> q = buffer.top();
      buffer.pop();
      emit(q);
    }
  }
  catch (const OfflineError&)
  {
    stopSink();
    cleanup_bag();
    throw;
  }
  catch (const std::exception& e)
  {
    stopSink();
    cleanup_bag();
    if (tty)
      std::fprintf(stderr, "\n");
    throw OfflineError(kExitCorruptBag, "bag '" + o.bag + "' is truncated or corrupt after " +
                                            std::to_string(sum.messages) + " messages (" + e.what() +
                                            "); nothing was written");
  }
  if (tty)
    std::fprintf(stderr, "\n");
  (void)status_total;
  try
  {
    sink.finish();
  }
  catch (const std::exception& e)
  {
    cleanup_bag();
    throw OfflineError(kExitOutput, std::string("writing the estimates: ") + e.what());
  }
  sum.texture_frames = sink_texture_frames;
  sum.sonar_used = sink_sonar_used;
  for (const auto& kv : sink_skipped)
    sum.skipped[kv.first] += kv.second;
  cpu["sink"] = sink.cpuS();
  sum.cpu_s = cpu;
  sum.cells = features.size();
  sum.tiles = texture.tileCount();
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (o.extract_only)
    return sum;
  if (camera_needed && sum.frames == sum.frames_refused)
  {
    cleanup_bag();
    throw OfflineError(kExitNoImages, "no camera image of '" + o.bag + "' could be used (" +
                                          std::to_string(sum.frames_refused) + " refused); nothing was written");
  }

  // Outputs: the map directory through a temporary directory swapped in whole; a good map is never replaced
  // by a partial one.
  if (out.isOpen())
    out.close();
  const std::string map_final = o.out_dir + "/map";
  const std::string map_tmp = o.out_dir + "/.map.partial-" + tag;
  const std::string map_old = o.out_dir + "/.map.old-" + tag;
  try
  {
    fs::remove_all(map_tmp, ec);
    visual_map::saveMapDirectory(map_tmp, texture, features, elevation);
    const std::string summary = sum.json();
    visual_map::writeFileAtomically(o.out_dir + "/offline_summary.json",
                                    std::vector<std::uint8_t>(summary.begin(), summary.end()));
    if (fs::exists(map_final))
      fs::rename(map_final, map_old);
    fs::rename(map_tmp, map_final);
    fs::remove_all(map_old, ec);
  }
  catch (const std::exception& e)
  {
    fs::remove_all(map_tmp, ec);
    if (!fs::exists(map_final) && fs::exists(map_old))
      fs::rename(map_old, map_final, ec);
    cleanup_bag();
    throw OfflineError(kExitOutput, std::string("writing the maps: ") + e.what());
  }

  if (!o.diagnostics_dir.empty())
  {
    std::ofstream cells(o.diagnostics_dir + "/cells.csv");
    cells.precision(10);
    cells << "row,stamp,x,y,mapped_x,mapped_y\n";
    for (std::size_t r = 0; r < loc_map.size(); ++r)
      cells << r << ',' << loc_map.stamp(r) << ',' << loc_map.positions()[r].x() << ',' << loc_map.positions()[r].y()
            << ',' << loc_map.mappedPosition(r).x() << ',' << loc_map.mappedPosition(r).y() << '\n';
  }
  // Metrics against ground truth: round_errors' figures from the series collected above (no pass over a bag).
  bool metrics_ok = true;
  if (sum.has_truth)
    metrics_ok = writeMetrics(series, o.rounds, o.localization, o.out_dir, log);
  else
    log << "offline_process: no " << kTruth << " in the bag: no metrics.json\n";
  if (write_bag)
  {
    fs::rename(est_bag_path, o.output_bag, ec);
    if (ec)  // another file system: copy, then remove the temporary
    {
      ec.clear();
      fs::copy_file(est_bag_path, o.output_bag, fs::copy_options::overwrite_existing, ec);
      if (!ec)
        fs::remove(est_bag_path, ec);
    }
    if (ec)
      throw OfflineError(kExitOutput, "cannot rename the output bag to '" + o.output_bag + "': " + ec.message());
  }
  if (!metrics_ok)
    throw OfflineError(kExitMetrics, "maps written to " + map_final + ", but the metrics failed");
  return sum;
}  // NOLINT(readability/fn_size)

}  // namespace ardrone_tools
