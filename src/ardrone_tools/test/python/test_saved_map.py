"""The localizer on a saved map, on the simulator (sim.launch, gym world, a 20 s loop, real time):
one run maps and saves RESULTS/map; then
  (c) map reuse: a second run with map:=that directory (mapping off) localizes from take-off;
  (b) kidnapped: the same with the EKF started 3 m and 0.5 rad off: the localizer, lost from the
      start, relocalizes over the whole map and the EKF re-anchors through its pose recovery;
  (d) offline: the map-reuse run's bag (recorded with its images) through offline_process on the same
      map localizes the frames and reaches the live run's error (the offline processor computes the
      experiments' numbers, so it must not localize worse than the live stack).
Each run is its own roslaunch on a free port (about 40 s wall each, 2 min for the module), in lockstep:
the simulator waits for the pipeline after each frame, so a loaded machine slows the runs down but
does not change which frames are localized."""
import math
import os
import socket
import subprocess
import sys

import pytest

from ardrone_tools import run_analysis

HERE = os.path.dirname(os.path.abspath(__file__))
SUITE = os.path.abspath(os.path.join(HERE, "..", "..", "..", ".."))
FLIGHT = os.path.join(HERE, "..", "data", "short_loop.yaml")

# Bounds, with margins for a loaded machine (measured values in the README).
MAX_RMS_XY_M = 0.10          # map reuse: the whole flight above 0.3 m
MIN_LOCALIZED = 0.5          # map reuse: share of frames with a fix
FIRST_FIX_WITHIN_FRAMES = 30  # map reuse: first fix among the first frames with features
RELOCALIZED_WITHIN_FRAMES = 150  # kidnapped: first whole-map fix (10 s of a 15 fps camera)
KIDNAPPED_MAX_RMS_XY_M = 0.15    # kidnapped: after the EKF re-anchored (error first below 0.3 m) + 2 s
# Offline against live on the same flight and map. In lockstep the live localizer tries every frame
# too (one not done within the lockstep timeout is counted late), but its EKF sees them at slightly
# different moments than offline: the offline fraction must reach the live one's minus 0.1, and its
# RMS error the live one's plus 3 cm. Measured: see the package README.
OFFLINE_FRACTION_MARGIN = 0.10
OFFLINE_RMS_MARGIN_M = 0.03


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def fly(results, *args, images=False):
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    cmd = ["roslaunch", "-p", str(port), os.path.join(SUITE, "launch", "sim.launch"), "world:=gym",
           "flight_file:=" + FLIGHT, "rounds:=1", "speed:=1.0", "images:=%s" % str(images).lower(),
           "results:=" + str(results), "lockstep:=true", "timeout_s:=300"] + list(args)
    proc = subprocess.run(cmd, env=env, timeout=400, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert proc.returncode == 0, proc.stdout[-4000:]
    pipeline = run_analysis.pipeline_of(str(results))
    sys.stderr.write("%s: pipeline %s\n" % (results, run_analysis.pipeline_verdict(pipeline)[1]))
    return run_analysis.read_run(os.path.join(str(results), "run.bag"))


@pytest.fixture(scope="module")
def saved_map(tmp_path_factory):
    results = tmp_path_factory.mktemp("mapping")
    fly(results, "localization:=false")
    path = results / "map"
    assert path.is_dir() and any(path.iterdir()), "no map saved in %s" % path
    return str(path)


@pytest.fixture(scope="module")
def reuse_run(saved_map, tmp_path_factory):
    """The map-reuse flight, its images recorded for the offline processor."""
    results = tmp_path_factory.mktemp("reuse")
    return str(results), fly(results, "map:=" + saved_map, images=True)


def test_a_saved_map_localizes_a_second_run_from_take_off(reuse_run):
    run = reuse_run[1]
    figures = run_analysis.round_figures(run, 1)[0]
    sys.stderr.write("map reuse: %s\n" % figures)
    assert run.results, "no localizer result"
    first_fix = next((i for i, r in enumerate(run.results) if r[1]), None)
    assert first_fix is not None and first_fix < FIRST_FIX_WITHIN_FRAMES, "first fix at frame %s" % first_fix
    assert figures["rms_xy_m"] < MAX_RMS_XY_M, figures
    assert figures["localized_fraction"] > MIN_LOCALIZED, figures


def test_kidnapped_over_a_saved_map_relocalizes_then_stays_within_bound(saved_map, tmp_path):
    run = fly(tmp_path, "map:=" + saved_map, "ekf_offset_x:=3.0", "ekf_offset_yaw:=0.5")
    errors = run.errors(min_altitude=-1.0)
    # The offset was applied: the EKF starts about 3 m off.
    assert math.hypot(errors[0][1], errors[0][2]) > 2.5, errors[0]
    first_reloc = next((i for i, r in enumerate(run.results) if r[2] and r[1]), None)
    sys.stderr.write("kidnapped: first relocalized fix at result %s of %d\n" % (first_reloc, len(run.results)))
    assert first_reloc is not None and first_reloc < RELOCALIZED_WITHIN_FRAMES, first_reloc
    anchored = next((e[0] for e in errors if math.hypot(e[1], e[2]) < 0.3), None)
    assert anchored is not None, "the EKF never came within 0.3 m of the truth"
    after = [math.hypot(e[1], e[2]) for e in run.errors() if e[0] > anchored + 2.0]
    assert len(after) > 100, "too little flight after re-anchoring (%d samples)" % len(after)
    rms = math.sqrt(sum(v * v for v in after) / len(after))
    sys.stderr.write("kidnapped: re-anchored %.1f s after start, then RMS %.4f m\n" % (anchored - errors[0][0], rms))
    assert rms < KIDNAPPED_MAX_RMS_XY_M, rms


def test_offline_processor_localizes_the_map_reuse_flight_like_the_live_run(saved_map, reuse_run, tmp_path):
    results, live_run = reuse_run
    live = run_analysis.round_figures(live_run, 1)[0]
    estimates = str(tmp_path / "estimates.bag")
    cmd = ["rosrun", "ardrone_tools", "offline_process", "--bag", os.path.join(results, "run.bag"),
           "--out", str(tmp_path), "--map", saved_map, "--mapping", "off", "--rounds", "1",
           "--output-bag", estimates, "--no-progress"]
    proc = subprocess.run(cmd, timeout=600, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert proc.returncode == 0, proc.stdout[-4000:]
    offline = run_analysis.round_figures(run_analysis.read_run(estimates), 1)[0]
    sys.stderr.write("map reuse: live %s\noffline %s\n" % (live, offline))
    assert offline["frames"] > 100, offline  # every frame of the bag went through the localizer
    assert offline["localized_fraction"] > MIN_LOCALIZED, offline
    assert offline["localized_fraction"] >= live["localized_fraction"] - OFFLINE_FRACTION_MARGIN, (live, offline)
    assert offline["rms_xy_m"] < MAX_RMS_XY_M, offline
    assert offline["rms_xy_m"] <= live["rms_xy_m"] + OFFLINE_RMS_MARGIN_M, (live, offline)
