// DriverRos's diagnostics: link, navdata, battery, video and configuration, from DroneClient::status().
#include <string>

#include "ardrone_driver/ros/driver_ros.h"
#include "ardrone_protocol/config_keys.h"

namespace ardrone_driver
{
void DriverRos::diagnoseLink(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  const ClientStatus s = client_->status();
  if (s.now_s > last_diag_s_)
  {
    const double dt = s.now_s - last_diag_s_;
    navdata_rate_hz_ = (s.navdata_delivered - last_diag_navdata_) / dt;
    image_rate_hz_ = (s.images_delivered - last_diag_images_) / dt;
  }
  last_diag_s_ = s.now_s;
  last_diag_navdata_ = s.navdata_delivered;
  last_diag_images_ = s.images_delivered;
  switch (s.state)
  {
    case LinkState::kLost:
      stat.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "link lost: no navdata for %.2f s", s.navdata_age_s);
      break;
    case LinkState::kWaiting:
      stat.summary(s.now_s > 2.0 ? diagnostic_msgs::DiagnosticStatus::ERROR : diagnostic_msgs::DiagnosticStatus::WARN,
                   "waiting for navdata from " + params_.drone_ip);
      break;
    case LinkState::kBootstrap:
    case LinkState::kConfiguring:
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, std::string("connected, ") + toString(s.state));
      break;
    case LinkState::kConnected:
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "connected");
      break;
  }
  stat.add("state", toString(s.state));
  stat.add("drone", params_.drone_ip);
  stat.add("model", params_.link.model);
  stat.add("firmware", s.firmware);
  stat.add("name", s.drone_name);
  stat.addf("navdata age (s)", "%.3f", s.navdata_age_s);
  stat.addf("navdata rate (Hz)", "%.1f", navdata_rate_hz_);
  stat.add("hovering (no fresh cmd_vel)", s.hovering);
  stat.add("active camera", ardrone_protocol::videoChannelName(s.active_channel));
  stat.add("AT datagrams sent", s.at_datagrams);
  stat.add("AT send errors", s.at_send_errors);
  stat.add("AT sequence", s.next_at_sequence);
  stat.add("foreign datagrams ignored", s.foreign_datagrams);
  std::string flags;
  for (int b = 0; b < 32; ++b)
  {
    if (s.drone_state & (1u << b))
    {
      flags += (flags.empty() ? "" : " ") + std::string(ardrone_protocol::stateBitName(b));
    }
  }
  stat.add("drone state", flags);
}

void DriverRos::diagnoseNavdata(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  const ardrone_protocol::NavdataStats s = client_->status().navdata;
  const uint64_t dropped = s.dropped();
  const uint64_t new_drops = dropped - last_diag_dropped_;
  last_diag_dropped_ = dropped;
  if (new_drops > 0)
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%lu navdata datagrams dropped since the last report",
                  static_cast<unsigned long>(new_drops));  // NOLINT(runtime/int)
  }
  else
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "decoding");
  }
  stat.add("accepted", s.accepted());
  for (size_t i = 1; i < s.packets.size(); ++i)
  {
    stat.add(std::string("dropped: ") + toString(static_cast<ardrone_protocol::NavdataStatus>(i)), s.packets[i]);
  }
  for (size_t i = 0; i < s.block_issues.size(); ++i)
  {
    stat.add(std::string("skipped: ") + toString(static_cast<ardrone_protocol::NavdataBlockIssue>(i)),
             s.block_issues[i]);
  }
}

void DriverRos::diagnoseBattery(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  const ClientStatus s = client_->status();
  if (!s.have_battery)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no battery reading yet");
    return;
  }
  if (s.battery_low || s.battery_percent < params_.battery_warn_percent)
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "battery low: %.0f%%", s.battery_percent);
  }
  else
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%.0f%%", s.battery_percent);
  }
  stat.addf("percent", "%.0f", s.battery_percent);
  stat.addf("voltage (V)", "%.3f", s.battery_voltage);
  stat.add("low-battery flag", s.battery_low);
}

void DriverRos::diagnoseVideo(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  const ClientStatus s = client_->status();
  const VideoCounters& v = s.video;
  if (params_.link.model == 1 && v.uvlc_pictures == 0)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                 v.connected ? "AR.Drone 1.0: no UVLC picture decoded yet" : "AR.Drone 1.0 video: no datagram yet");
  }
  else if (!v.connected)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "video not connected");
  }
  else
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%.1f images/s", image_rate_hz_);
  }
  stat.add("connected", v.connected);
  stat.add("connections", v.connects);
  stat.add("bytes", v.bytes);
  stat.add("PaVE frames", v.frames);
  stat.add("UDP datagrams", v.udp_datagrams);
  stat.add("images published", s.images_delivered);
  stat.add("images before the channel ACK (dropped)", v.unlabelled);
  for (size_t i = 0; i < v.pave_errors.size(); ++i)
  {
    stat.add(std::string("PaVE: ") + toString(static_cast<ardrone_protocol::PaveError>(i)), v.pave_errors[i]);
  }
  for (size_t i = 0; i < v.decode.size(); ++i)
  {
    stat.add(std::string("decoder: ") + toString(static_cast<VideoDecodeStatus>(i)), v.decode[i]);
  }
  if (params_.link.model == 1)
  {
    stat.add("UVLC pictures", v.uvlc_pictures);
    for (size_t i = 0; i < v.uvlc_errors.size(); ++i)
    {
      stat.add(std::string("UVLC: ") + toString(static_cast<UvlcError>(i)), v.uvlc_errors[i]);
    }
  }
}

void DriverRos::diagnoseConfig(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  const ClientStatus s = client_->status();
  if (s.config_failed > 0)
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%lu configuration writes not acknowledged",
                  static_cast<unsigned long>(s.config_failed));  // NOLINT(runtime/int)
  }
  else if (s.config_busy)
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%zu writes pending", s.config_pending);
  }
  else
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "configured");
  }
  stat.add("acknowledged", s.config_acknowledged);
  stat.add("failed", s.config_failed);
  stat.add("retries", s.config_retries);
  stat.add("pending", s.config_pending);
  stat.add("requested camera", ardrone_protocol::videoChannelName(s.requested_channel));
}

}  // namespace ardrone_driver
