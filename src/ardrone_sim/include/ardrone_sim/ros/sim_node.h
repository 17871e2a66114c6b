#ifndef ARDRONE_SIM_ROS_SIM_NODE_H
#define ARDRONE_SIM_ROS_SIM_NODE_H

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <ardrone_msgs/CamSelect.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/Twist.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <std_msgs/Empty.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include "ardrone_sim/ros/stamp_only.h"
#include "ardrone_sim/sim_config.h"
#include "ardrone_sim/simulator.h"

namespace ardrone_sim
{
// ardrone_sim_node: the Simulator behind the driver's ROS interface. Steps the model at 200 Hz
// of sim time and drives /clock (paced by `speed`); publishes /ardrone/navdata, imu, velocity,
// sonar, mag, the active camera's image_raw + camera_info (stamp = capture time, published
// after the video latency), /ground_truth/odometry (+ tf map -> ground_truth) and the static
// sensor mounts; takes cmd_vel (ardrone_autonomy semantics, timeout -> hover), takeoff, land,
// reset, and serves togglecam, setcamchannel, flattrim. /diagnostics: the real-time factor reached
// against `speed`, flight state, battery, and the counts of cmd_vel refused, clamped and timed out.
//
// Lockstep (lockstep/enabled): after publishing a bottom camera frame the node stops stepping (sim
// time stands still) until every lockstep topic with a publisher has carried a message whose
// header stamp is at or after that frame's stamp, the pipeline's "frame done" (by default the
// feature extractor's /visual_map/frame_features, the mapper's /visual_map/frame_done and the
// localizer's /localizer/result). After lockstep/timeout_s of wall time it goes on and counts the
// frame late (diagnostics key frames_late, which run_summary.json's pipeline section collects).
class SimNode
{
public:
  // Reads the parameters, loads the world and the mounts; throws std::exception with a message
  // naming the problem (the main logs it as FATAL and exits non-zero).
  SimNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

  // Runs until ROS shuts down.
  void run();

private:
  enum class Event
  {
    kTakeoff,
    kLand,
    kReset
  };

  void cmdVelCallback(const geometry_msgs::Twist::ConstPtr& msg);
  void eventCallback(Event event);
  bool toggleCamCallback(std_srvs::Empty::Request& req, std_srvs::Empty::Response& res);
  bool setCamChannelCallback(ardrone_msgs::CamSelect::Request& req, ardrone_msgs::CamSelect::Response& res);
  bool flatTrimCallback(std_srvs::Empty::Request& req, std_srvs::Empty::Response& res);
  // One model step: apply the queued inputs, step, publish what is due.
  void stepOnce();
  void publishStaticTransforms();
  void reportSimulation(diagnostic_updater::DiagnosticStatusWrapper& stat);
  // Lockstep: subscribe the acknowledging topics; record one's stamp; wait for frame `stamp`.
  void setupLockstep();
  void ackCallback(std::size_t index, const ros::MessageEvent<StampOnly const>& event);
  // Blocks until `stamp` is acknowledged by every connected ack topic or the timeout; returns
  // false on a timeout (the frame is late).
  bool waitForPipeline(const ros::Time& stamp);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  SimConfig config_;
  std::unique_ptr<Simulator> sim_;

  std::mutex mutex_;  // guards sim_ and the inputs below, shared with the callbacks
  std::vector<Event> events_;
  bool have_command_ = false;
  double last_command_time_s_ = 0.0;
  bool command_timed_out_ = false;

  ros::Publisher clock_pub_;
  ros::Publisher navdata_pub_;
  ros::Publisher imu_pub_;
  ros::Publisher velocity_pub_;
  ros::Publisher sonar_pub_;
  ros::Publisher mag_pub_;
  ros::Publisher truth_pub_;
  image_transport::ImageTransport image_transport_;
  image_transport::CameraPublisher bottom_pub_;
  image_transport::CameraPublisher front_pub_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  tf2_ros::StaticTransformBroadcaster static_broadcaster_;
  std::vector<ros::Subscriber> subscribers_;
  std::vector<ros::ServiceServer> services_;

  double next_navdata_s_ = 0.0;
  double next_truth_s_ = 0.0;

  diagnostic_updater::Updater updater_;
  // What the diagnostics report (guarded by mutex_).
  std::uint64_t commands_ = 0;
  std::uint64_t commands_refused_ = 0;
  std::uint64_t commands_clamped_ = 0;
  std::uint64_t command_timeouts_ = 0;
  std::uint64_t frames_published_ = 0;
  // Real-time factor over the last report: sim and wall seconds at the previous one.
  double report_sim_s_ = -1.0;
  double report_wall_s_ = 0.0;

  // Lockstep state (guarded by ack_mutex_, not mutex_: the wait must not block the callbacks).
  struct AckTopic
  {
    std::string topic;
    ros::Subscriber subscriber;
    ros::Time last_stamp;
    bool checked = false;  // its message type was checked to start with a std_msgs/Header
    bool usable = true;    // false: no header, ignored
  };
  std::mutex ack_mutex_;
  std::condition_variable ack_cv_;
  std::vector<AckTopic> acks_;
  ros::Time pending_frame_stamp_;  // the latest bottom frame published, waited for after the step
  bool frame_pending_ = false;
  std::uint64_t lockstep_frames_ = 0;  // frames waited for
  std::uint64_t lockstep_late_ = 0;    // frames whose wait timed out
  double lockstep_wait_s_ = 0.0;       // wall seconds spent waiting, in total
  double lockstep_wait_max_s_ = 0.0;
};

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_ROS_SIM_NODE_H
