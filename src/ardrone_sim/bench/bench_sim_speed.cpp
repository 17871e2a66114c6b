// Speed of the simulation core (no ROS) on one thread: simulated seconds per wall second with the
// bottom camera rendering at 60 fps (AR.Drone 1 176x144 and AR.Drone 2 320x240, all noise on,
// flying over the gym floor), the render time per frame (floor + boxes) and the whole camera
// pipeline per frame (render + blur + white balance + noise), and the model + sensor step alone.
// Prints a table and writes DIR/sim_speed.json (ardrone_common's bench report).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "ardrone_common/bench_report.h"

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
  ardrone_common::BenchArgs args("Speed of the simulation core on one thread over a world (default: the gym).");
  args.option("world", ARDRONE_SIM_CONFIG_DIR "/worlds/gym.yaml", "world YAML");
  if (!args.parse(argc, argv))
  {
    return 2;
  }
  cv::setNumThreads(1);
  std::shared_ptr<const ardrone_sim::World> world;
  try
  {
    world = std::make_shared<ardrone_sim::World>(ardrone_sim::loadWorld(args.get("world")));
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "bench_sim_speed: %s\n", e.what());
    return 1;
  }

  ardrone_common::BenchReport report(
      "sim_speed",
      "ardrone_sim core on one thread over the gym world, all noise on: sim seconds per wall second and per CPU "
      "second of the thread (*_cpu: the cost on one core, independent of the load) with the bottom camera at 60 fps "
      "(goal >= 20), frames delivered per sim second (60 minus drops), CPU time per frame of the render (floor warp "
      "+ boxes) and of the whole camera pipeline (render, blur, white balance, noise), and of the 200 Hz model + "
      "sensor step without camera");
  for (int model : {1, 2})
  {
    SimParams p;
    p.sensors.drone_model = model;
    p.bottom_camera.fps = 60.0;
    const Run run = fly(p, world, 30.0);
    const std::pair<double, double> cost = frameCost(model, world);
    const std::string size = model == 1 ? "176x144" : "320x240";
    report.add("realtime_factor_60fps_" + size, run.realtime_factor, "x real time");
    report.add("realtime_factor_cpu_60fps_" + size, run.realtime_factor_cpu, "x real time");
    report.add("frames_per_sim_s_" + size, run.frames / 30.0, "frames/s");
    report.add("render_ms_" + size, cost.first, "ms");
    report.add("camera_pipeline_ms_" + size, cost.second, "ms");
  }
  SimParams no_camera;
  no_camera.bottom_camera.fps = 0.1;
  const Run model_only = fly(no_camera, world, 60.0);
  report.add("realtime_factor_cpu_model_and_sensors", model_only.realtime_factor_cpu, "x real time");
  report.add("step_us_model_and_sensors", 1e6 * 0.005 / model_only.realtime_factor_cpu, "us");
  report.note("world", args.get("world"));
  return ardrone_common::finishBench(report, args);
}
