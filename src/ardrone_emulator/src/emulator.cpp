#include "ardrone_emulator/emulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "ardrone_protocol/ardrone1_camera.h"

namespace ardrone_emulator
{
namespace
{
constexpr size_t kVideoQueueFrames = 2;       // frames waiting for the encoder; older ones are skipped
constexpr double kVideoSendTimeoutS = 0.5;    // a client that takes longer for one frame is dropped
constexpr double kControlSendTimeoutS = 1.0;  // configuration dump
constexpr double kControlClientWaitS = 1.0;   // a dump waits this long for a control client
constexpr size_t kUdpBufferBytes = 2048;      // AT datagrams above 1024 bytes are refused anyway
// codec_fps cap: capture stamps lie on the 5 ms model grid, so a 15 fps camera's frames are 65 or
// 70 ms apart; a frame passes when it is at most one step + 1 ms early.
constexpr double kVideoFpsSlackExtraS = 1e-3;

// Running mean over every sample.
void accumulate(double value, uint64_t count, double* mean)
{
  *mean += (value - *mean) / static_cast<double>(count);
}
}  // namespace

Emulator::Emulator(std::unique_ptr<ardrone_sim::Simulator> sim, const EmulatorParams& params)
    : params_(params), sim_(std::move(sim)), start_time_(std::chrono::steady_clock::now())
{
  params_.validate();
  if (!sim_)
  {
    throw std::invalid_argument("Emulator: no simulator");
  }
  firmware_ = std::make_unique<DroneFirmware>(sim_.get(), params_);
  ardrone1_ = firmware_->ardrone1();
}

Emulator::~Emulator()
{
  stop();
}

double Emulator::monoNow() const
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count();
}

void Emulator::setStepCallback(std::function<void(const ardrone_sim::DroneState&)> callback)
{
  step_callback_ = std::move(callback);
}

void Emulator::setStreamCallback(std::function<void(const ardrone_sim::CameraFrame&, const cv::Mat&)> callback)
{
  stream_callback_ = std::move(callback);
}

void Emulator::setNavdataFilter(std::function<bool(std::vector<uint8_t>&)> filter)
{
  navdata_filter_ = std::move(filter);
}

void Emulator::setVideoFilter(std::function<bool(std::vector<uint8_t>&)> filter)
{
  video_filter_ = std::move(filter);
}

void Emulator::setAtTap(std::function<void(const uint8_t*, size_t, double)> tap)
{
  at_tap_ = std::move(tap);
}

void Emulator::setLinkUp(bool up)
{
  link_up_ = up;
}

void Emulator::rebootFirmware()
{
  std::lock_guard<std::mutex> lock(mutex_);
  firmware_ = std::make_unique<DroneFirmware>(sim_.get(), params_);
}

void Emulator::start()
{
  if (running_)
  {
    return;
  }
  navdata_socket_.bind(params_.bind_ip, static_cast<uint16_t>(params_.navdata_port));
  at_socket_.bind(params_.bind_ip, static_cast<uint16_t>(params_.at_port));
  if (ardrone1_)
  {
    // AR.Drone 1.0: UVLC pictures over UDP to whoever sent the wake-up byte (docs/VIDEO_ARDRONE1.md).
    ardrone_protocol::UvlcVideoServer::Params vp;
    vp.bind_ip = params_.bind_ip;
    vp.port = static_cast<uint16_t>(params_.video_port);
    uvlc_server_ = std::make_unique<ardrone_protocol::UvlcVideoServer>(vp);
    uvlc_server_->setFilter(video_filter_);
  }
  else
  {
    video_listener_.listen(params_.bind_ip, static_cast<uint16_t>(params_.video_port));
  }
  control_listener_.listen(params_.bind_ip, static_cast<uint16_t>(params_.control_port));
  navdata_port_ = navdata_socket_.localPort();
  at_port_ = at_socket_.localPort();
  video_port_ = ardrone1_ ? uvlc_server_->localPort() : video_listener_.localPort();
  control_port_ = control_listener_.localPort();
  running_ = true;
  threads_.emplace_back(&Emulator::droneLoop, this);
  if (ardrone1_)
  {
    threads_.emplace_back(&Emulator::uvlcVideoLoop, this);
  }
  else
  {
    threads_.emplace_back(&Emulator::videoLoop, this);
  }
  threads_.emplace_back(&Emulator::controlLoop, this);
}

void Emulator::stop()
{
  running_ = false;
  video_cv_.notify_all();
  control_cv_.notify_all();
  for (std::thread& t : threads_)
  {
    t.join();
  }
  threads_.clear();
  navdata_socket_.close();
  at_socket_.close();
  video_listener_.close();
  uvlc_server_.reset();
  control_listener_.close();
}

void Emulator::readUdp(double now_s)
{
  uint8_t buffer[kUdpBufferBytes];
  size_t size = 0;
  ardrone_protocol::Endpoint from;
  while (at_socket_.receive(buffer, sizeof(buffer), &size, &from))
  {
    if (link_up_)
    {
      if (at_tap_)
      {
        at_tap_(buffer, size, now_s);
      }
      std::lock_guard<std::mutex> lock(mutex_);
      firmware_->onAtDatagram(buffer, size, from, now_s);
    }
  }
  while (navdata_socket_.receive(buffer, sizeof(buffer), &size, &from))
  {
    if (link_up_)
    {
      std::lock_guard<std::mutex> lock(mutex_);
      firmware_->onNavdataDatagram(buffer, size, from, now_s);
    }
  }
}

void Emulator::droneLoop()
{
  const double step_s = sim_->params().step_s;
  double due_s = monoNow() + step_s;
  while (running_)
  {
    // Between steps: serve the UDP ports until the next step is due.
    while (running_)
    {
      const double left = due_s - monoNow();
      if (left <= 0.0)
      {
        break;
      }
      const int fds[2] = {at_socket_.fd(), navdata_socket_.fd()};
      if (waitReadable(fds, 2, left) >= 0)
      {
        readUdp(monoNow());
      }
    }
    readUdp(monoNow());
    const double now = monoNow();
    FirmwareOutput out;
    ardrone_sim::DroneState truth;
    std::optional<ardrone_protocol::Endpoint> client;
    int codec_fps = 30;
    int bitrate_kbps = params_.video_bitrate_kbps;
    int video_channel = 0;
    std::vector<std::string> dumps;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      max_lateness_s_ = std::max(max_lateness_s_, now - due_s);
      if (now - due_s > params_.max_lag_s)
      {
        due_s = now;  // suspended or starved: restart the pacing instead of bursting to catch up
        ++pacing_resets_;
      }
      out = firmware_->step(now);
      ++steps_;
      truth = sim_->truth();
      client = firmware_->navdataClient();
      codec_fps = firmware_->codecFps();
      bitrate_kbps = firmware_->videoBitrateKbps();
      video_channel = sim_->videoChannel();
      for (int i = firmware_->takeConfigDumpRequests(); i > 0; --i)
      {
        dumps.push_back(firmware_->configDump());
      }
      for (int i = firmware_->takeCustomConfigDumpRequests(); i > 0; --i)
      {
        dumps.push_back(firmware_->customConfigDump());
      }
    }
    due_s += step_s;

    if (link_up_ && client && !out.navdata.empty() && (!navdata_filter_ || navdata_filter_(out.navdata)) &&
        !navdata_socket_.sendTo(*client, out.navdata.data(), out.navdata.size()))
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++navdata_send_errors_;
    }
    if (!dumps.empty() && link_up_)
    {
      std::lock_guard<std::mutex> lock(control_mutex_);
      control_queue_.insert(control_queue_.end(), dumps.begin(), dumps.end());
      control_cv_.notify_all();
    }
    if (!out.frames.empty())
    {
      std::lock_guard<std::mutex> lock(video_mutex_);
      for (ardrone_sim::CameraFrame& f : out.frames)
      {
        ++video_status_.video_frames_in;
        video_queue_.push_back(VideoJob{std::move(f), now, codec_fps, bitrate_kbps, video_channel});
        while (video_queue_.size() > kVideoQueueFrames)
        {
          video_queue_.pop_front();
          ++video_status_.video_frames_skipped;
        }
      }
      video_cv_.notify_all();
    }
    if (step_callback_)
    {
      step_callback_(truth);
    }
  }
}

bool Emulator::nextVideoJob(bool client_connected, VideoJob* job)
{
  std::unique_lock<std::mutex> lock(video_mutex_);
  video_status_.video_connected = client_connected;
  video_cv_.wait_for(lock, std::chrono::milliseconds(20), [this] { return !video_queue_.empty() || !running_; });
  if (video_queue_.empty())
  {
    return false;
  }
  *job = std::move(video_queue_.front());
  video_queue_.pop_front();
  return true;
}

void Emulator::countSentLocked(double encode_ms, double latency_ms, uint64_t bytes, bool idr)
{
  EmulatorStatus& v = video_status_;
  ++v.video_frames_sent;
  v.video_idr_frames += idr ? 1 : 0;
  v.video_bytes_sent += bytes;
  accumulate(encode_ms, v.video_frames_sent, &v.video_encode_ms_mean);
  accumulate(latency_ms, v.video_frames_sent, &v.video_latency_ms_mean);
  v.video_encode_ms_max = std::max(v.video_encode_ms_max, encode_ms);
}

void Emulator::videoLoop()
{
  std::unique_ptr<H264Encoder> encoder;
  TcpConnection client;
  bool need_idr = true;
  double last_capture_s = -1e9;
  uint64_t stream_position = 0;
  const double camera_fps = std::max(sim_->params().bottom_camera.fps, sim_->params().front_camera.fps);
  const double fps_slack_s = sim_->params().step_s + kVideoFpsSlackExtraS;
  while (running_)
  {
    if (link_up_)
    {
      TcpConnection c = video_listener_.accept(0.0);
      if (c.open())
      {
        client = std::move(c);  // the newest client replaces the old one
        need_idr = true;
        std::lock_guard<std::mutex> lock(video_mutex_);
        ++video_status_.video_connections;
      }
    }
    if (client.open() && !client.drain())
    {
      client.close();
    }
    VideoJob job;
    if (!nextVideoJob(client.open(), &job))
    {
      continue;
    }
    const bool over_rate = job.frame.capture_time_s - last_capture_s < 1.0 / job.codec_fps - fps_slack_s;
    if (!client.open() || !link_up_ || over_rate)
    {
      std::lock_guard<std::mutex> lock(video_mutex_);
      ++video_status_.video_frames_skipped;
      continue;
    }
    const double t0 = monoNow();
    cv::Mat stream;
    toStreamImage(job.frame.image_rgb, &stream);
    if (stream_callback_)
    {
      stream_callback_(job.frame, stream);
    }
    const int fps = std::max(1, static_cast<int>(std::lround(std::min<double>(job.codec_fps, camera_fps))));
    if (!encoder || encoder->params().fps != fps)
    {
      H264Encoder::Params p;
      p.fps = fps;
      p.gop_frames = params_.video_gop_frames;
      p.bitrate_kbps = std::clamp(job.bitrate_kbps, 100, 20000);
      encoder = std::make_unique<H264Encoder>(p);
      need_idr = true;
    }
    if (encoder->params().bitrate_kbps != job.bitrate_kbps)
    {
      encoder->setBitrate(job.bitrate_kbps);
    }
    EncodedFrame encoded;
    if (!encoder->encode(stream, need_idr, &encoded))
    {
      std::lock_guard<std::mutex> lock(video_mutex_);
      ++video_status_.video_encode_errors;
      continue;
    }
    need_idr = need_idr && !encoded.idr;
    const std::vector<uint8_t> pave = paveFrame(
        encoded, job.frame.frame_number,
        static_cast<uint32_t>(std::llround(std::max(0.0, job.frame.capture_time_s) * 1000.0)), stream_position);
    const double encode_ms = (monoNow() - t0) * 1000.0;
    const bool sent = client.sendAll(pave.data(), pave.size(), kVideoSendTimeoutS);
    const double latency_ms = (monoNow() - job.delivered_s) * 1000.0;
    std::lock_guard<std::mutex> lock(video_mutex_);
    if (!sent)
    {
      client.close();  // stalled or gone; it reconnects and gets an IDR
      need_idr = true;
      ++video_status_.video_frames_skipped;
      continue;
    }
    last_capture_s = job.frame.capture_time_s;
    stream_position += encoded.annexb.size();
    countSentLocked(encode_ms, latency_ms, pave.size(), encoded.idr);
  }
}

void Emulator::uvlcVideoLoop()
{
  // The latest image of each camera: a picture-in-picture channel shows both, and is sent when a
  // frame of its large camera arrives. Before the small camera's first frame its inset is black.
  cv::Mat front(ardrone_protocol::kArdrone1FrontHeightPx, ardrone_protocol::kArdrone1FrontWidthPx, CV_8UC3,
                cv::Scalar::all(0));
  cv::Mat bottom(ardrone_protocol::kArdrone1BottomHeightPx, ardrone_protocol::kArdrone1BottomWidthPx, CV_8UC3,
                 cv::Scalar::all(0));
  double last_capture_s = -1e9;
  const double fps_slack_s = sim_->params().step_s + kVideoFpsSlackExtraS;
  std::vector<uint8_t> picture;
  while (running_)
  {
    if (link_up_)
    {
      // Wake-up bytes (the SDK sends one on start and after each 1 s without a picture).
      while (uvlc_server_->pollWakeup(monoNow(), 0.0))
      {
        std::lock_guard<std::mutex> lock(video_mutex_);
        ++video_status_.video_connections;
      }
    }
    VideoJob job;
    if (!nextVideoJob(uvlc_server_->hasClient(), &job))
    {
      continue;
    }
    const bool is_bottom = job.frame.camera == ardrone_sim::CameraId::kBottom;
    cv::Mat& latest = is_bottom ? bottom : front;
    if (job.frame.image_rgb.cols == latest.cols && job.frame.image_rgb.rows == latest.rows)
    {
      job.frame.image_rgb.copyTo(latest);
    }
    else
    {
      cv::resize(job.frame.image_rgb, latest, latest.size(), 0.0, 0.0, cv::INTER_AREA);
    }
    // Channels 1 and 3 show the bottom camera large, 0 and 2 the front one.
    const bool bottom_large = job.video_channel == 1 || job.video_channel == 3;
    const bool over_rate = job.frame.capture_time_s - last_capture_s < 1.0 / job.codec_fps - fps_slack_s;
    if (bottom_large != is_bottom || !uvlc_server_->hasClient() || !link_up_ || over_rate)
    {
      std::lock_guard<std::mutex> lock(video_mutex_);
      ++video_status_.video_frames_skipped;
      continue;
    }
    const double t0 = monoNow();
    if (stream_callback_)
    {
      int w = 0;
      int h = 0;
      ardrone_protocol::composeArdrone1Picture(job.video_channel, front.data, bottom.data, picture, w, h);
      stream_callback_(job.frame, cv::Mat(h, w, CV_8UC3, picture.data()));
    }
    const uint64_t bytes_before = uvlc_server_->bytesSent();
    const bool sent = uvlc_server_->sendPicture(job.video_channel, front.data, bottom.data, job.frame.frame_number);
    const double encode_ms = (monoNow() - t0) * 1000.0;
    const double latency_ms = (monoNow() - job.delivered_s) * 1000.0;
    std::lock_guard<std::mutex> lock(video_mutex_);
    if (!sent)
    {
      ++video_status_.video_frames_skipped;
      ++video_status_.video_encode_errors;
      continue;
    }
    last_capture_s = job.frame.capture_time_s;
    countSentLocked(encode_ms, latency_ms, uvlc_server_->bytesSent() - bytes_before, true);  // UVLC: all intra
  }
}

void Emulator::controlLoop()
{
  TcpConnection client;
  struct Pending
  {
    std::string dump;
    double since_s;
  };
  std::vector<Pending> pending;
  while (running_)
  {
    if (link_up_)
    {
      TcpConnection c = control_listener_.accept(0.05);
      if (c.open())
      {
        client = std::move(c);
        std::lock_guard<std::mutex> lock(control_mutex_);
        ++control_connections_;
      }
    }
    else
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (client.open() && !client.drain())
    {
      client.close();
    }
    {
      std::lock_guard<std::mutex> lock(control_mutex_);
      for (std::string& d : control_queue_)
      {
        pending.push_back(Pending{std::move(d), monoNow()});
      }
      control_queue_.clear();
    }
    std::vector<Pending> keep;
    for (Pending& p : pending)
    {
      if (client.open() && link_up_)
      {
        if (client.sendAll(reinterpret_cast<const uint8_t*>(p.dump.data()), p.dump.size(), kControlSendTimeoutS))
        {
          std::lock_guard<std::mutex> lock(control_mutex_);
          ++config_dumps_sent_;
        }
        else
        {
          client.close();
        }
      }
      else if (monoNow() - p.since_s < kControlClientWaitS)
      {
        keep.push_back(std::move(p));  // the client may still be connecting
      }
    }
    pending.swap(keep);
  }
}

EmulatorStatus Emulator::status() const
{
  EmulatorStatus s;
  {
    std::lock_guard<std::mutex> lock(video_mutex_);
    s = video_status_;
  }
  s.running = running_;
  s.link_up = link_up_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const DroneFirmware& f = *firmware_;
    s.firmware = f.counters();
    s.last_config_rejection = f.lastConfigRejection();
    s.state = f.state();
    s.bootstrap = f.bootstrap();
    s.demo = f.demoMode();
    s.com_watchdog = f.comWatchdog();
    s.com_lost = f.comLost();
    s.flight_state = sim_->truth().flight_state;
    s.video_channel = sim_->videoChannel();
    s.navdata_client = f.navdataClient();
    s.at_client = f.atClient();
    s.last_pcmd = f.lastPcmd();
    s.last_pcmd_sequence = f.lastPcmdSequence();
    s.at_parse_errors = f.parser().totalErrors();
    s.steps = steps_;
    s.pacing_resets = pacing_resets_;
    s.max_lateness_s = max_lateness_s_;
    s.navdata_send_errors = navdata_send_errors_;
  }
  {
    std::lock_guard<std::mutex> lock(control_mutex_);
    s.control_connections = control_connections_;
    s.config_dumps_sent = config_dumps_sent_;
  }
  return s;
}

}  // namespace ardrone_emulator
