// Speed of the simulation core (no ROS) on one thread: simulated seconds per wall second with the
// bottom camera rendering at 60 fps (AR.Drone 1 176x144 and AR.Drone 2 320x240, all noise on,
// flying over the gym floor), the render time per frame (floor + boxes) and the whole camera
// pipeline per frame (render + blur + white balance + noise), and the model + sensor step alone.
// Prints a table and writes DIR/sim_speed.json.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "ardrone_sim/simulator.h"

namespace
{
using Clock = std::chrono::steady_clock;
using ardrone_sim::CameraId;
using ardrone_sim::PilotCommand;
using ardrone_sim::SimParams;
using ardrone_sim::Simulator;

double secondsSince(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU time of this thread (s): the cost on one core, whatever else the machine is running.
double threadCpuSeconds()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// A flight pattern: forward with a slow turn, then sideways, then hover, repeating.
PilotCommand pattern(double t)
{
  PilotCommand c;
  const double phase = std::fmod(t, 9.0);
  if (phase < 6.0)
  {
    c.hover = false;
    c.forward = phase < 3.0 ? 0.08 : 0.0;
    c.left = phase >= 3.0 ? 0.06 : 0.0;
    c.yaw_left = 0.1;
  }
  return c;
}

struct Run
{
  double realtime_factor = 0.0;      // sim s per wall s
  double realtime_factor_cpu = 0.0;  // sim s per CPU s of this thread
  double frames = 0.0;
};

// Flies `sim_seconds` after take-off and returns sim seconds per wall second.
Run fly(const SimParams& params, const std::shared_ptr<const ardrone_sim::World>& world, double sim_seconds)
{
  Simulator sim(params, world);
  sim.takeoff();
  for (int i = 0; i < 1000; ++i)
  {
    sim.step();
  }
  sim.takeFrames();
  const int steps = static_cast<int>(sim_seconds / params.step_s);
  Run run;
  const Clock::time_point t0 = Clock::now();
  const double cpu0 = threadCpuSeconds();
  for (int i = 0; i < steps; ++i)
  {
    if (i % 20 == 0)
    {
      sim.setCommand(pattern(sim.time()));
    }
    sim.step();
    run.frames += static_cast<double>(sim.takeFrames().size());
  }
  run.realtime_factor = sim_seconds / secondsSince(t0);
  run.realtime_factor_cpu = sim_seconds / (threadCpuSeconds() - cpu0);
  return run;
}

// Milliseconds per frame of the geometric render alone and of the whole camera pipeline.
std::pair<double, double> frameCost(int drone_model, const std::shared_ptr<const ardrone_sim::World>& world)
{
  SimParams p;
  p.sensors.drone_model = drone_model;
  Simulator sim(p, world);
  sim.takeoff();
  for (int i = 0; i < 1000; ++i)
  {
    sim.step();
  }
  const int n = 300;
  cv::Mat image;
  double cpu0 = threadCpuSeconds();
  for (int i = 0; i < n; ++i)
  {
    sim.render(CameraId::kBottom, &image);
  }
  const double render_ms = 1e3 * (threadCpuSeconds() - cpu0) / n;
  ardrone_sim::CameraSimulator camera(CameraId::kBottom, sim.camera(CameraId::kBottom),
                                      sim.mounts().T_base_bottom_camera, 60.0, p.noise, 1);
  ardrone_sim::FloorRenderer renderer(world, p.render);
  std::deque<Eigen::Isometry3d> history;
  ardrone_sim::DroneState state = sim.truth();
  cpu0 = threadCpuSeconds();
  for (int i = 0; i < n; ++i)
  {
    state.position_m.x() += 0.01;  // 2 m/s at 200 Hz steps: visible blur
    history.push_back(state.pose());
    if (history.size() > 3)
    {
      history.pop_front();
    }
    camera.step(i / 60.0, 0.005, true, state, history, &renderer);
  }
  const double pipeline_ms = 1e3 * (threadCpuSeconds() - cpu0) / n;
  return {render_ms, pipeline_ms};
}
}  // namespace

int main(int argc, char** argv)
{
  std::string out_dir = ".";
  std::string world_file = ARDRONE_SIM_CONFIG_DIR "/worlds/gym.yaml";
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc)
    {
      out_dir = argv[++i];
    }
    else if (std::strcmp(argv[i], "--world") == 0 && i + 1 < argc)
    {
      world_file = argv[++i];
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--out DIR] [--world WORLD.yaml]\n", argv[0]);
      return 2;
    }
  }
  cv::setNumThreads(1);
  std::shared_ptr<const ardrone_sim::World> world;
  try
  {
    world = std::make_shared<ardrone_sim::World>(ardrone_sim::loadWorld(world_file));
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "bench_sim_speed: %s\n", e.what());
    return 1;
  }

  std::vector<std::pair<std::string, double>> figures;
  for (int model : {1, 2})
  {
    SimParams p;
    p.sensors.drone_model = model;
    p.bottom_camera.fps = 60.0;
    const Run run = fly(p, world, 30.0);
    const std::pair<double, double> cost = frameCost(model, world);
    const std::string size = model == 1 ? "176x144" : "320x240";
    figures.emplace_back("realtime_factor_60fps_" + size, run.realtime_factor);
    figures.emplace_back("realtime_factor_cpu_60fps_" + size, run.realtime_factor_cpu);
    figures.emplace_back("frames_per_sim_s_" + size, run.frames / 30.0);
    figures.emplace_back("render_ms_" + size, cost.first);
    figures.emplace_back("camera_pipeline_ms_" + size, cost.second);
  }
  SimParams no_camera;
  no_camera.bottom_camera.fps = 0.1;
  const Run model_only = fly(no_camera, world, 60.0);
  figures.emplace_back("realtime_factor_cpu_model_and_sensors", model_only.realtime_factor_cpu);
  figures.emplace_back("step_us_model_and_sensors", 1e6 * 0.005 / model_only.realtime_factor_cpu);

  std::printf("%-40s %12s\n", "figure", "value");
  for (const auto& f : figures)
  {
    std::printf("%-40s %12.3f\n", f.first.c_str(), f.second);
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  const std::string path = out_dir + "/sim_speed.json";
  std::ofstream json(path);
  if (!json)
  {
    std::fprintf(stderr, "bench_sim_speed: cannot write %s\n", path.c_str());
    return 1;
  }
  json
      << "{\n  \"description\": \"ardrone_sim core on one thread over the gym world, all noise on: sim seconds per "
         "wall second and per CPU second of the thread (*_cpu: the cost on one core, independent of the load) with the "
         "bottom camera at 60 fps (goal >= 20), frames delivered per sim second (60 minus drops), CPU time per frame "
         "of the render (floor warp + boxes) and of the whole camera pipeline (render, blur, white balance, noise), "
         "and of the 200 Hz model + sensor step without camera\",\n";
  json << "  \"units\": \"x real time for realtime_factor_*, frames per sim s, ms per frame for *_ms, us per step\"";
  for (const auto& f : figures)
  {
    json << ",\n  \"" << f.first << "\": " << f.second;
  }
  json << "\n}\n";
  std::printf("wrote %s\n", path.c_str());
  return 0;
}
